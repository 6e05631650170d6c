// Parsing of the mock host's CTH-like deck (docs/host.md, section "Deck").
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "driver_stub/hydro/input/deck.hpp"

namespace ver::hydro {

/// Reads and parses `file`; throws DeckError naming the file, line and keyword.
Deck read_deck(const std::filesystem::path& file);

/// Parses deck text; `file` is used in messages (and kept in Deck::file).
Deck parse_deck(std::string_view text, std::string_view file);

/// Variants of a deck without editing it (`ver run --mode`, `--cells`): sets the mode and/or
/// the number of cells (0: unchanged), checks the deck again and changes its hash (restart
/// dumps belong to the variant). Throws DeckError.
void override_deck(Deck& deck, std::optional<Mode> mode, int cells);

}  // namespace ver::hydro
