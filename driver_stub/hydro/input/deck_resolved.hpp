// The resolved deck (docs/host.md, "Output"): the deck as the run used it, every key with its
// value, '$ default' after the keys the deck left to their defaults, the VP_data file as an
// absolute path and the command-line overrides (--mode, --cells, --threads) applied. Written
// as deck_resolved.in into the run folder and echoed in the head of every CSV; `ver run
// deck_resolved.in` repeats the run bit for bit.
#pragma once

#include <string>

#include "driver_stub/hydro/input/deck.hpp"

namespace ver::hydro {

/// The resolved deck text; `vp_data` is the VP_data file the run used (empty: none needed).
std::string resolved_deck(const Deck& deck, const std::string& vp_data);

}  // namespace ver::hydro
