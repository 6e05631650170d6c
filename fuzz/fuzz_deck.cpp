// libFuzzer target: the mock host's deck parser (driver_stub/hydro/input/deck_parser) on arbitrary
// bytes. Its contract: a Deck, or a DeckError naming file, line and keyword. Any other
// exception escapes and aborts the target (libFuzzer records the input as a crash).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/deck_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ver::hydro::Deck deck = ver::hydro::parse_deck(text, "fuzz.in");
    static_cast<void>(deck);
  } catch (const ver::hydro::DeckError& e) {
    if (std::string_view(e.what()).find("fuzz.in") == std::string_view::npos) std::abort();
  }
  return 0;
}
