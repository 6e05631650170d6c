// The one error type of deck reading and set-up: the message names the file, the line and the
// keyword ("decks/a.in:12: keyword 'cfl': 1.5 is outside (0, 0.9]").
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace ver::hydro {

class DeckError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `bytes` with every byte outside printable ASCII written as \xHH (a binary deck's bytes in a
/// message; a NUL no longer cuts the message).
std::string escaped(std::string_view bytes);

/// "FILE:LINE: keyword 'KEY': MESSAGE" (LINE omitted when 0, the keyword part when empty);
/// control characters of the keyword and the message escaped.
[[noreturn]] void deck_fail(std::string_view file, int line, std::string_view keyword,
                            std::string_view message);

}  // namespace ver::hydro
