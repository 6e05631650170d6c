#include "driver_stub/hydro/input/deck_lexer.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ver::hydro {

namespace {

std::string lowered(std::string_view word) {
  std::string out(word);
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

bool separator(char ch) {
  return std::isspace(static_cast<unsigned char>(ch)) != 0 || ch == '=' || ch == ',';
}

DeckLine lex_line(std::string_view line, int number) {
  DeckLine out;
  out.number = number;
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string_view::npos || line[first] == '*') return out;
  if (const auto comment = line.find_first_of("$#"); comment != std::string_view::npos)
    line = line.substr(0, comment);
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && separator(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !separator(line[i])) ++i;
    if (i > start) {
      const std::string_view word = line.substr(start, i - start);
      out.tokens.push_back(Token{std::string(word), lowered(word), number});
    }
  }
  return out;
}

}  // namespace

std::vector<DeckLine> lex_deck(std::string_view text) {
  std::vector<DeckLine> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto end = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    ++number;
    DeckLine lexed = lex_line(line, number);
    if (!lexed.tokens.empty()) lines.push_back(std::move(lexed));
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return lines;
}

std::optional<double> parse_number(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  if (word.empty()) return std::nullopt;
  double value = 0.0;
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

unsigned long long fnv1a(std::string_view bytes, unsigned long long seed) {
  unsigned long long h = seed;
  for (const char ch : bytes) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace ver::hydro
