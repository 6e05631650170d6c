#include "driver_stub/hydro/input/deck_reader.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

namespace {

constexpr std::array<std::string_view, 9> kBlocks{"title",  "control",  "mesh",   "eos", "epdata",
                                                  "diatom", "boundary", "tracer", "edit"};

bool is_block(std::string_view word) {
  for (const auto b : kBlocks)
    if (b == word) return true;
  return false;
}

}  // namespace

namespace {

/// Records `message` in `errors`, or throws it without a collector.
void record(DeckErrors* errors, std::string_view file, int line, std::string_view keyword,
            std::string_view message) {
  if (errors == nullptr) deck_fail(file, line, keyword, message);
  errors->add(line, keyword, message);
}

}  // namespace

std::vector<Block> split_blocks(std::string_view file, const std::vector<DeckLine>& lines,
                                DeckErrors* errors) {
  std::vector<Block> blocks;
  std::size_t i = 0;
  while (i < lines.size()) {
    const DeckLine& open = lines[i];
    const Token& word = open.tokens.front();
    if (word.lower == "*eor*" || word.lower == "genin") {  // CTH's record markers
      ++i;
      continue;
    }
    if (!is_block(word.lower)) {
      record(errors, file, word.line, word.text,
             "not a block keyword (allowed: title, control, mesh, eos, epdata, diatom, "
             "boundary, tracer, edit)");
      for (++i; i < lines.size() && !is_block(lines[i].tokens.front().lower); ++i) {
      }
      continue;
    }
    Block block{word.lower, word.line, {}, errors};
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
      if (is_block(first) && lines[i].tokens.size() == 1) {  // "edit = 1e-6" is a key
        record(errors, file, lines[i].number, lines[i].tokens.front().text,
               fmt::format("block '{}' opened at line {} is not closed by '{}'", block.name,
                           block.line, end_word));
        closed = true;  // recorded: the block ends here, the next one opens
        break;
      }
      block.lines.push_back(lines[i]);
    }
    if (!closed)
      record(errors, file, block.line, block.name,
             fmt::format("block not closed: '{}' missing before the end of the file", end_word));
    blocks.push_back(std::move(block));
  }
  return blocks;
}

void each_line(const Block& block, const std::function<void(const DeckLine&)>& read) {
  for (const DeckLine& line : block.lines) {
    try {
      read(line);
    } catch (const DeckError& e) {
      if (block.errors == nullptr) throw;
      block.errors->add(e.what());
    }
  }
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

Cursor::Cursor(std::string_view file, std::vector<Token> tokens, int end_line, DeckErrors* errors)
    : file_(file), tokens_(std::move(tokens)), end_line_(end_line), errors_(errors) {}

Cursor Cursor::of_block(std::string_view file, const Block& block) {
  std::vector<Token> tokens;
  for (const auto& line : block.lines)
    tokens.insert(tokens.end(), line.tokens.begin(), line.tokens.end());
  const int end = block.lines.empty() ? block.line : block.lines.back().number;
  return Cursor(file, std::move(tokens), end, block.errors);
}

Cursor Cursor::of_line(std::string_view file, const DeckLine& line, DeckErrors* errors) {
  return Cursor(file, line.tokens, line.number, errors);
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

void Cursor::guard(const Token& key, std::span<const std::string_view> keys,
                   const std::function<void()>& read) {
  guard_if(
      key,
      [&](const Token& t) {
        for (const auto k : keys)
          if (k == t.lower) return true;
        return false;
      },
      read);
}

void Cursor::guard_if(const Token& key, const std::function<bool(const Token&)>& is_key,
                      const std::function<void()>& read) {
  const std::size_t start = pos_;
  try {
    read();
  } catch (const DeckError& e) {
    if (errors_ == nullptr) throw;
    errors_->add(e.what());
    // A bad value was taken: skip any further numbers of the key. The key itself was bad
    // (unknown, repeated): skip its values, up to a known key or the next line.
    const bool value_taken = pos_ > start;
    while (!done()) {
      const Token& t = tokens_[pos_];
      if (value_taken && !parse_number(t.text)) break;
      const bool opens_line = pos_ == 0 || tokens_[pos_ - 1].line != t.line;
      if (is_key(t) || (opens_line && t.line != key.line)) break;
      ++pos_;
    }
  }
}

void Cursor::each_key(std::span<const std::string_view> keys,
                      const std::function<void(const Token&)>& read) {
  while (!done()) {
    const Token& key = next();
    guard(key, keys, [&] { read(key); });
  }
}

void Cursor::report(int line, std::string_view keyword, std::string_view message) const {
  record(errors_, file_, line, keyword, message);
}

}  // namespace ver::hydro
