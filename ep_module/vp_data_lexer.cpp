#include "ep_module/vp_data_lexer.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace ver::vp_lex {

bool LineReader::next(Line& line) {
  if (rest_.empty()) return false;
  const std::size_t end = rest_.find('\n');
  std::string_view text = rest_.substr(0, end);
  rest_ = end == std::string_view::npos ? std::string_view{} : rest_.substr(end + 1);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  line.text = text;
  line.number = ++number_;
  return true;
}

namespace {

bool in_range(unsigned char c, unsigned lo, unsigned hi) {
  return c >= lo && c <= hi;
}

/// Length of the valid UTF-8 sequence starting at `s[i]` (a byte >= 0x80), 0 when invalid.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto at = [&](std::size_t k) -> unsigned char {
    return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0;
  };
  const unsigned char lead = at(0);
  const auto cont = [&](std::size_t k) { return in_range(at(k), 0x80, 0xBF); };
  if (in_range(lead, 0xC2, 0xDF)) return cont(1) ? 2 : 0;
  if (in_range(lead, 0xE0, 0xEF)) {
    const unsigned lo = lead == 0xE0 ? 0xA0 : 0x80;  // no overlong forms
    const unsigned hi = lead == 0xED ? 0x9F : 0xBF;  // no surrogates
    return in_range(at(1), lo, hi) && cont(2) ? 3 : 0;
  }
  if (in_range(lead, 0xF0, 0xF4)) {
    const unsigned lo = lead == 0xF0 ? 0x90 : 0x80;  // no overlong forms
    const unsigned hi = lead == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
    return in_range(at(1), lo, hi) && cont(2) && cont(3) ? 4 : 0;
  }
  return 0;
}

bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

bool is_key_char(char c) {
  return is_name_char(c) && c != '-' && c != '.';
}

bool is_comment_char(char c) {
  return c == '*' || c == '#' || c == '!' || c == '$';
}

std::size_t skip_blanks(std::string_view s, std::size_t i) {
  while (i < s.size() && is_blank(s[i])) ++i;
  return i;
}

std::string quote_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7F) return std::string{'\'', c, '\''};
  static constexpr char kHex[] = "0123456789ABCDEF";
  return std::string{'b', 'y', 't', 'e', ' ', '0', 'x', kHex[u >> 4], kHex[u & 0xF]};
}

NameScan name_error(std::string message) {
  return NameScan{{}, {}, std::move(message)};
}

bool non_finite_word(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  const std::string upper = to_upper(text);
  return upper == "NAN" || upper == "INF" || upper == "INFINITY" || upper.starts_with("NAN(");
}

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-' || c == 'e' || c == 'E' ||
         c == 'd' || c == 'D';
}

}  // namespace

std::optional<std::size_t> find_bad_byte(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size()) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t') || c == 0x7F) return i;
      ++i;
      continue;
    }
    const std::size_t n = utf8_length(line, i);
    if (n == 0) return i;
    i += n;
  }
  return std::nullopt;
}

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

bool is_separator(char c) {
  return is_blank(c) || c == ',';
}

char to_upper(char c) {
  return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}

std::string to_upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = to_upper(c);
  return out;
}

LineKind classify(std::string_view line) {
  const std::size_t first = skip_blanks(line, 0);
  if (first == line.size()) return LineKind::kBlank;
  if (is_comment_char(line[first])) return LineKind::kComment;
  return first == 0 ? LineKind::kRowStart : LineKind::kContinuation;
}

std::string_view strip_inline_comment(std::string_view line) {
  return line.substr(0, line.find_first_of("#!"));
}

NameScan scan_name(std::string_view line) {
  std::string_view name;
  std::size_t end = 0;
  if (!line.empty() && line.front() == '"') {
    const std::size_t close = line.find('"', 1);
    if (close == std::string_view::npos) {
      return name_error("unterminated double quote in the material name; expected \"NAME\"");
    }
    name = line.substr(1, close - 1);
    end = close + 1;
  } else {
    while (end < line.size() && is_name_char(line[end])) ++end;
    name = line.substr(0, end);
  }
  for (char c : name) {
    if (!is_name_char(c)) {
      return name_error("character " + quote_char(c) +
                        " in the material name; a name has letters, digits, '_', '-', '.'");
    }
  }
  if (name.empty()) {
    const std::string found = end < line.size() ? ", found " + quote_char(line[end]) : "";
    return name_error("a row must start with a material name (letters, digits, '_', '-', '.')" +
                      found);
  }
  std::string_view rest = line.substr(end);
  if (!rest.empty() && !is_separator(rest.front())) {
    return name_error("unexpected " + quote_char(rest.front()) +
                      " after the material name; expected a blank or ','");
  }
  if (const std::size_t next = skip_blanks(rest, 0); next < rest.size() && rest[next] == '=') {
    return name_error("the line starts with '" + std::string(name) +
                      " =' in column 1, but a line starting in column 1 begins a new row "
                      "named by its first word; indent continuation lines");
  }
  return NameScan{name, rest, {}};
}

PairScan scan_pairs(std::string_view text) {
  PairScan scan;
  std::size_t i = 0;
  const auto fail = [&](std::string_view key, std::string message) {
    scan.malformed = true;
    scan.bad_key = key;
    scan.error = std::move(message);
    return scan;
  };
  while (true) {
    while (i < text.size() && is_separator(text[i])) ++i;
    if (i == text.size()) return scan;
    const std::size_t key_begin = i;
    while (i < text.size() && is_key_char(text[i])) ++i;
    const std::string_view key = text.substr(key_begin, i - key_begin);
    i = skip_blanks(text, i);
    if (key.empty()) {
      // i < text.size(): text[key_begin] is neither a separator nor a key character
      if (text[i] == '=') return fail(key, "expected a key before '='; pairs are KEY = value");
      return fail(key, "expected KEY = value, found " + quote_char(text[i]));
    }
    if (i == text.size() || text[i] != '=') {
      return fail(key, "expected '=' after " + to_upper(key) + "; pairs are written KEY = value");
    }
    i = skip_blanks(text, i + 1);
    const std::size_t value_begin = i;
    while (i < text.size() && !is_separator(text[i])) ++i;
    if (i == value_begin) {
      return fail(
          key, "missing value after '" + to_upper(key) + " ='; expected KEY = value on one line");
    }
    scan.pairs.push_back(Pair{key, text.substr(value_begin, i - value_begin)});
  }
}

Number parse_number(std::string_view text) {
  if (non_finite_word(text)) return Number{0.0, NumberError::kNotFinite};
  if (text.size() > 1 && text.front() == '+' && text[1] != '+' && text[1] != '-') {
    text.remove_prefix(1);
  }
  std::string buffer(text);
  for (char& c : buffer) {
    if (!is_number_char(c)) return Number{0.0, NumberError::kNotNumber};
    if (c == 'd' || c == 'D') c = 'e';
  }
  double value = 0.0;
  const char* end = buffer.data() + buffer.size();
  const auto [ptr, ec] = std::from_chars(buffer.data(), end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return Number{0.0, NumberError::kOutOfRange};
  if (ec != std::errc{} || ptr != end) return Number{0.0, NumberError::kNotNumber};
  if (!std::isfinite(value)) return Number{0.0, NumberError::kNotFinite};
  return Number{value, NumberError::kNone};
}

bool equal_ci(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (to_upper(a[i]) != to_upper(b[i])) return false;
  }
  return true;
}

std::optional<KeyMatch> find_key(std::string_view upper) {
  for (const KeyInfo& k : kKeys) {
    if (upper == k.name) return KeyMatch{k.key, false};
    if (!k.alias.empty() && upper == k.alias) return KeyMatch{k.key, true};
  }
  return std::nullopt;
}

std::string all_key_names() {
  std::string out;
  for (const KeyInfo& k : kKeys) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

std::string with_unit(std::string_view text, std::string_view unit) {
  return unit == "1" ? std::string(text) : fmt::format("{} {}", text, unit);
}

std::string range_text(const KeyInfo& k) {
  switch (k.bound) {
    case Bound::kPositive:
      return with_unit("(0, inf)", k.unit);
    case Bound::kNonNegative:
      return with_unit("[0, inf)", k.unit);
    case Bound::kAboveOne:
      return with_unit("(1, inf)", k.unit);
    case Bound::kUnitInterval:
      return with_unit("[0, 1)", k.unit);
    case Bound::kFinite:
      return k.key == Key::LGEP1 || k.key == Key::LGEP2 ? with_unit("[-30, 30]", k.unit)
                                                        : with_unit("(-inf, inf)", k.unit);
    case Bound::kTensileYield:
      return k.key == Key::Y1T
                 ? fmt::format("(-inf, 0) {0} (tension = compression) or (0, inf) {0}", k.unit)
                 : fmt::format("(0, inf) {} when Y1T > 0 (ignored when Y1T < 0)", k.unit);
  }
  return {};
}

std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 40;
  if (text.size() <= kShown) return fmt::format("\"{}\"", text);
  return fmt::format("\"{}...\"", text.substr(0, kShown));
}

}  // namespace ver::vp_lex
