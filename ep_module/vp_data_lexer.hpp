// Lexical layer of the VP_data reader (ep_module/vp_data.hpp): lines, bytes, comments,
// material names, KEY = value pairs, numbers, and the key vocabulary (names, aliases, range
// texts of diagnostics). Internal to the library; the format is described in docs/vp_data.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ep_module/vp_keys.hpp"

namespace ver::vp_lex {

inline constexpr std::size_t kMaxLineLength = 4096;               // bytes, without the terminator
inline constexpr std::size_t kMaxFileSize = 16u * 1024u * 1024u;  // 16 MiB

/// One physical line: its text without "\n" / "\r\n" and its 1-based number.
struct Line {
  std::string_view text;
  int number = 0;
};

/// Walks the lines of a text without copying: split on '\n', a trailing '\r' is dropped
/// from each line, and a final '\n' adds no empty line.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  bool next(Line& line);

 private:
  std::string_view rest_;
  int number_ = 0;
};

/// Offset of the first byte that is not printable ASCII, tab or part of a valid UTF-8
/// sequence (control characters, DEL, and malformed, overlong or surrogate UTF-8 are bad).
std::optional<std::size_t> find_bad_byte(std::string_view line);

enum class LineKind {
  kBlank,         // only spaces and tabs
  kComment,       // first non-blank character is '*', '#', '!' or '$'
  kRowStart,      // first character is not blank: starts a material row
  kContinuation,  // starts with a space or tab: continues the current row
};
LineKind classify(std::string_view line);

/// The data part of a line: everything before the first '#' or '!'.
std::string_view strip_inline_comment(std::string_view line);

bool is_blank(char c);
bool is_separator(char c);  // blank or ','
char to_upper(char c);
std::string to_upper(std::string_view s);

/// Material name at the start of a row line: [A-Za-z0-9_.-]+, optionally in double quotes,
/// followed by a separator or the end of the line.
struct NameScan {
  std::string_view name;  // without quotes; empty on error
  std::string_view rest;  // text after the name
  std::string error;      // non-empty when the name is malformed
};
NameScan scan_name(std::string_view line);

/// One KEY = value pair as written (key not yet upper-cased or resolved).
struct Pair {
  std::string_view key;
  std::string_view value;
};

/// Pairs of one line's data part; scanning stops at the first malformed pair.
struct PairScan {
  std::vector<Pair> pairs;
  bool malformed = false;
  std::string_view bad_key;  // key text of the malformed pair, when there is one
  std::string error;         // what was expected
};
PairScan scan_pairs(std::string_view text);

enum class NumberError {
  kNone,
  kNotNumber,   // not a decimal number, or trailing characters
  kNotFinite,   // NaN or infinity
  kOutOfRange,  // overflows, or underflows to zero, in double
};
struct Number {
  double value = 0.0;
  NumberError error = NumberError::kNone;
};
/// Decimal number, Fortran exponents included (1.0d-3, 1.0D+3, 1e3, 2., .5, +1).
Number parse_number(std::string_view text);

/// Case-insensitive ASCII comparison.
bool equal_ci(std::string_view a, std::string_view b);

/// A key name or alias (upper case) resolved to its key.
struct KeyMatch {
  Key key;
  bool alias;  // spelled as KeyInfo::alias
};
std::optional<KeyMatch> find_key(std::string_view upper);

/// "RHO, C0G, ..., AHTS"
std::string all_key_names();

/// "text unit", or "text" for a dimensionless unit ("1").
std::string with_unit(std::string_view text, std::string_view unit);

/// The allowed range of a key on its own, with its unit, as printed in diagnostics.
std::string range_text(const KeyInfo& k);

/// Text in double quotes, shortened to 40 characters.
std::string quoted(std::string_view text);

}  // namespace ver::vp_lex
