#include "driver_stub/hydro/input/deck_reader.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

std::string escaped(std::string_view bytes) {
  std::string out;
  for (const char ch : bytes) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u >= 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(u));
    else
      out += ch;
  }
  return out;
}

namespace {

/// Control characters escaped (a word of a binary file echoed in a message); UTF-8 kept.
std::string printable(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(u));
    else
      out += ch;
  }
  return out;
}

}  // namespace

void deck_fail(std::string_view file, int line, std::string_view keyword,
               std::string_view message) {
  std::string where(file);
  if (line > 0) where += fmt::format(":{}", line);
  if (keyword.empty()) throw DeckError(fmt::format("{}: {}", where, printable(message)));
  throw DeckError(
      fmt::format("{}: keyword '{}': {}", where, printable(keyword), printable(message)));
}

namespace {

constexpr std::array<std::string_view, 9> kBlocks{"title",  "control",  "mesh",   "eos", "epdata",
                                                  "diatom", "boundary", "tracer", "edit"};

bool is_block(std::string_view word) {
  for (const auto b : kBlocks)
    if (b == word) return true;
  return false;
}

}  // namespace

std::vector<Block> split_blocks(std::string_view file, const std::vector<DeckLine>& lines) {
  std::vector<Block> blocks;
  std::size_t i = 0;
  while (i < lines.size()) {
    const DeckLine& open = lines[i];
    const Token& word = open.tokens.front();
    if (word.lower == "*eor*" || word.lower == "genin") {  // CTH's record markers
      ++i;
      continue;
    }
    if (!is_block(word.lower))
      deck_fail(file, word.line, word.text,
                "not a block keyword (allowed: title, control, mesh, eos, epdata, diatom, "
                "boundary, tracer, edit)");
    Block block{word.lower, word.line, {}};
    if (open.tokens.size() > 1) {
      DeckLine rest{open.number, {open.tokens.begin() + 1, open.tokens.end()}};
      block.lines.push_back(std::move(rest));
    }
    ++i;
    if (block.name == "title") {  // one line: the rest of this line, else the next line
      if (block.lines.empty() && i < lines.size()) block.lines.push_back(lines[i++]);
      blocks.push_back(std::move(block));
      continue;
    }
    const std::string end_word = "end" + block.name;
    bool closed = false;
    for (; i < lines.size(); ++i) {
      const std::string& first = lines[i].tokens.front().lower;
      if (first == end_word || first == "end") {
        closed = true;
        ++i;
        break;
      }
      if (is_block(first) && lines[i].tokens.size() == 1)  // "edit = 1e-6" is a key
        deck_fail(file, lines[i].number, lines[i].tokens.front().text,
                  fmt::format("block '{}' opened at line {} is not closed by '{}'", block.name,
                              block.line, end_word));
      block.lines.push_back(lines[i]);
    }
    if (!closed)
      deck_fail(file, block.line, block.name,
                fmt::format("block not closed: '{}' missing before the end of the file", end_word));
    blocks.push_back(std::move(block));
  }
  return blocks;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::text() const {
  const auto bound = [](double b) {
    if (std::isinf(b)) return std::string(b > 0 ? "inf" : "-inf");
    return fmt::format("{}", b);
  };
  return fmt::format("{}{}, {}{}", lo_open ? '(' : '[', bound(lo), bound(hi), hi_open ? ')' : ']');
}

Cursor::Cursor(std::string_view file, std::vector<Token> tokens, int end_line)
    : file_(file), tokens_(std::move(tokens)), end_line_(end_line) {}

Cursor Cursor::of_block(std::string_view file, const Block& block) {
  std::vector<Token> tokens;
  for (const auto& line : block.lines)
    tokens.insert(tokens.end(), line.tokens.begin(), line.tokens.end());
  const int end = block.lines.empty() ? block.line : block.lines.back().number;
  return Cursor(file, std::move(tokens), end);
}

Cursor Cursor::of_line(std::string_view file, const DeckLine& line) {
  return Cursor(file, line.tokens, line.number);
}

const Token& Cursor::peek() const {
  if (done()) deck_fail(file_, end_line_, "", "unexpected end of the block");
  return tokens_[pos_];
}

const Token& Cursor::next() {
  const Token& t = peek();
  ++pos_;
  return t;
}

const Token& Cursor::word(const Token& key) {
  if (done()) deck_fail(file_, key.line, key.text, "a value is missing after it");
  return next();
}

double Cursor::number(const Token& key, const Range& range) {
  const Token& v = word(key);
  const auto value = parse_number(v.text);
  if (!value)
    deck_fail(file_, v.line, key.text, fmt::format("'{}' is not a finite number", v.text));
  if (!range.contains(*value))
    deck_fail(file_, v.line, key.text,
              fmt::format("{} is outside the allowed range {}", v.text, range.text()));
  return *value;
}

long Cursor::integer(const Token& key, long lo, long hi) {
  const double v = number(key, Range{static_cast<double>(lo), static_cast<double>(hi)});
  if (v != std::floor(v))
    deck_fail(file_, key.line, key.text, fmt::format("{} is not an integer", v));
  return static_cast<long>(v);
}

void Cursor::once(const Token& key, std::set<std::string>& seen, std::string_view where,
                  std::string_view as) const {
  if (!seen.insert(as.empty() ? key.lower : std::string(as)).second)
    deck_fail(file_, key.line, key.text, fmt::format("given twice in {}", where));
}

void Cursor::unknown(const Token& key, std::string_view block, std::string_view allowed) const {
  deck_fail(file_, key.line, key.text,
            fmt::format("unknown in block '{}' (allowed: {})", block, allowed));
}

}  // namespace ver::hydro
