#include "driver_stub/hydro/input/deck_error.hpp"

#include <fmt/format.h>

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

std::string deck_message(std::string_view file, int line, std::string_view keyword,
                         std::string_view message) {
  std::string where(file);
  if (line > 0) where += fmt::format(":{}", line);
  if (keyword.empty()) return fmt::format("{}: {}", where, printable(message));
  return fmt::format("{}: keyword '{}': {}", where, printable(keyword), printable(message));
}

void deck_fail(std::string_view file, int line, std::string_view keyword,
               std::string_view message) {
  throw DeckError(deck_message(file, line, keyword, message));
}

void DeckErrors::add(std::string message) {
  messages_.push_back(std::move(message));
  if (messages_.size() >= cap_) throw Full{};
}

void DeckErrors::finish() const {
  if (messages_.empty()) return;
  std::string all;
  for (const auto& m : messages_) all += (all.empty() ? "" : "\n") + m;
  if (messages_.size() >= cap_)
    all += fmt::format(
        "\n{}: stopped after {} errors (the cap): there may be more; fix these and read the deck "
        "again",
        file_, cap_);
  throw DeckError(all);
}

}  // namespace ver::hydro
