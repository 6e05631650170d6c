// Set-up of a P-alpha material from its deck lines: the solid's constants from the VP_data row
// the eos line names (read through the ABI's UINEP, as the VER material reads it, so both
// models share one solid), then the model and its von Mises strength. Throws DeckError naming
// the line.
#pragma once

#include <string>
#include <string_view>

#include "driver_stub/hydro/materials/p_alpha.hpp"
#include "driver_stub/hydro/materials/p_alpha_strength.hpp"

namespace ver::hydro {

struct PAlphaMaterial {
  PAlpha model;
  PAlphaStrength strength;
};

/// The material of the palpha line at `line` naming VP_data row `row`; `vm` may be null (no
/// strength).
PAlphaMaterial make_p_alpha(std::string_view deck_file, int line, const std::string& row,
                            const PAlphaParams& params, const VonMisesParams* vm,
                            const std::string& vp_file);

}  // namespace ver::hydro
