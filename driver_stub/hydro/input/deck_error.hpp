// The one error type of deck reading and set-up: the message names the file, the line and the
// keyword ("decks/a.in:12: keyword 'cfl': 1.5 is outside (0, 0.9]"), and the collector that
// lets the reader report every error of a deck in one pass.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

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
std::string deck_message(std::string_view file, int line, std::string_view keyword,
                         std::string_view message);

/// Throws DeckError(deck_message(...)).
[[noreturn]] void deck_fail(std::string_view file, int line, std::string_view keyword,
                            std::string_view message);

/// The errors of one deck, in the order found, up to a cap. Reaching the cap throws
/// DeckErrors::Full (not a DeckError, so that no block's recovery catches it); the reader then
/// throws the one DeckError of finish().
class DeckErrors {
 public:
  static constexpr std::size_t kCap = 20;
  struct Full {};

  explicit DeckErrors(std::string file, std::size_t cap = kCap)
      : file_(std::move(file)), cap_(cap) {}

  /// Records one message (already "FILE:LINE: keyword 'KEY': ..."); throws Full at the cap.
  void add(std::string message);
  void add(int line, std::string_view keyword, std::string_view message) {
    add(deck_message(file_, line, keyword, message));
  }
  std::size_t count() const { return messages_.size(); }
  const std::string& file() const { return file_; }

  /// Throws one DeckError listing every message, one per line (the last line says so when the
  /// cap stopped the reading); returns when there is none.
  void finish() const;

 private:
  std::string file_;
  std::size_t cap_;
  std::vector<std::string> messages_;
};

}  // namespace ver::hydro
