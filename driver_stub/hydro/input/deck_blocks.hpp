// The block parsers of the deck (one file per group of blocks) and the cross-checks.
#pragma once

#include <set>
#include <string>
#include <string_view>

#include "driver_stub/hydro/input/deck.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/deck_reader.hpp"

namespace ver::hydro {

void parse_control(std::string_view file, const Block& block, Control& control);
void parse_mesh(std::string_view file, const Block& block, Mesh& mesh);
void parse_tracer(std::string_view file, const Block& block, TracerSpec& tracers);
void parse_edit(std::string_view file, const Block& block, Edit& edit);
void parse_eos(std::string_view file, const Block& block, Deck& deck);
void parse_epdata(std::string_view file, const Block& block, Deck& deck);
void parse_diatom(std::string_view file, const Block& block, Deck& deck);
void parse_boundary(std::string_view file, const Block& block, Deck& deck);

/// Reads one state key (material, density, temperature, pressure, energy, velocity) into
/// `state`; false when `key` is not one of them.
bool parse_state_key(Cursor& cursor, const Token& key, StateSpec& state);

/// The rules between blocks (materials referenced exist, VER materials have both lines,
/// ranges against the mesh, ...): every violation is recorded in `errors`, except for the rules
/// that read a block named in `unclean` (its values may be the defaults of a failed key).
void check_deck(Deck& deck, DeckErrors& errors, const std::set<std::string>& unclean);

/// The same on a deck whose blocks are clean; throws one DeckError listing every violation.
void check_deck(Deck& deck);

}  // namespace ver::hydro
