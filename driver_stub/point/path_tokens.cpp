#include "driver_stub/point/path_tokens.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ver::point {

std::vector<std::string> tokenize(std::string_view line) {
  if (const auto comment = line.find_first_of("#!"); comment != std::string_view::npos)
    line = line.substr(0, comment);
  std::vector<std::string> words;
  std::string current;
  const auto flush = [&] {
    if (!current.empty()) words.push_back(std::move(current));
    current.clear();
  };
  for (const char ch : line) {
    if (std::isspace(static_cast<unsigned char>(ch)) != 0) {
      flush();
    } else if (ch == '=') {
      flush();
      words.emplace_back("=");
    } else {
      current += ch;
    }
  }
  flush();
  return words;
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

std::string lower(std::string_view word) {
  std::string out(word);
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

}  // namespace ver::point
