// The KEY = VALUE pairs of one line of the resolved deck, with the keys the deck left to their
// defaults named in a trailing comment.
#pragma once

#include <fmt/format.h>

#include <cctype>
#include <set>
#include <string>
#include <utility>

namespace ver::hydro {

/// The shortest text that reads back to the same double (the parser's from_chars).
inline std::string deck_number(double v) {
  return fmt::format("{}", v);
}

class KeyLine {
 public:
  explicit KeyLine(const std::set<std::string>& given) : given_(given) {}
  void add(const char* key, double v) { add_text(key, deck_number(v)); }
  void add_text(const char* key, const std::string& v) {
    text_ += fmt::format(" {} = {}", key, v);
    note(key);
  }
  /// Text written as is after the line's head (keys that are always given).
  void raw(const std::string& text) { text_ += text; }
  /// A key whose default is "not set" (no value the parser takes): a note only.
  void unset(const char* key, const char* meaning) {
    defaults_ += fmt::format("{}{} ({})", defaults_.empty() ? "" : ", ", key, meaning);
  }
  /// A comment closing the line ("  $ ...").
  void trailing(std::string comment) { trailing_ = std::move(comment); }
  std::string finish() const {
    return (defaults_.empty() ? text_ : fmt::format("{}  $ default: {}", text_, defaults_)) +
           trailing_;
  }

 private:
  void note(const char* key) {
    std::string lower(key);
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (given_.count(lower) == 0)
      defaults_ += fmt::format("{}{}", defaults_.empty() ? "" : ", ", key);
  }
  const std::set<std::string>& given_;
  std::string text_, defaults_, trailing_;
};

}  // namespace ver::hydro
