// The block parsers of the deck (one file per group of blocks) and the cross-checks.
#pragma once

#include <string_view>

#include "driver_stub/hydro/input/deck.hpp"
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
/// ranges against the mesh, ...).
void check_deck(Deck& deck);

}  // namespace ver::hydro
