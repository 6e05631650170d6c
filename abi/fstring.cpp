#include "abi/fstring.hpp"

#include <algorithm>

namespace ver::abi {

std::optional<std::string_view> input_string(const char* text, ver_strlen length,
                                             bool trim_leading) {
  if (length > kMaxInputLength || (text == nullptr && length != 0)) return std::nullopt;
  std::string_view s(text == nullptr ? "" : text, length);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.remove_suffix(1);
  if (trim_leading)
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

bool output_string(std::string_view s, char* out, ver_strlen length) {
  if (out == nullptr || s.size() > length) return false;
  std::copy(s.begin(), s.end(), out);
  std::fill(out + s.size(), out + length, ' ');
  return true;
}

void output_truncated(std::string_view s, char* out, ver_strlen length) {
  if (out == nullptr) return;
  output_string(s.substr(0, std::min<std::size_t>(s.size(), length)), out, length);
}

}  // namespace ver::abi
