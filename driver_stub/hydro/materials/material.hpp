// The host's materials: copper (Mie-Grueneisen, optionally Steinberg-Guinan), ideal gas, VER
// (through the hooks) and the P-alpha comparator (optionally von Mises). Void is not a
// material: it is the part of a cell no material fills. Dispatch is by a tag, once per block of
// cells, never per cell.
#pragma once

#include <string>
#include <vector>

#include "driver_stub/hydro/input/deck.hpp"
#include "driver_stub/hydro/materials/extra_variable.hpp"
#include "driver_stub/hydro/materials/ideal_gas.hpp"
#include "driver_stub/hydro/materials/mie_gruneisen.hpp"
#include "driver_stub/hydro/materials/p_alpha_input.hpp"
#include "driver_stub/hydro/materials/steinberg_guinan.hpp"
#include "driver_stub/hydro/materials/ver_model.hpp"

namespace ver::hydro {

enum class StrengthKind { kNone, kSteinbergGuinan, kVer, kVonMises };

struct Material {
  int id = 0;        // the deck's material number
  std::string name;  // output name ("copper", "sand")
  EosKind eos = EosKind::kMieGruneisen;
  StrengthKind strength = StrengthKind::kNone;
  MieGruneisen mg;
  IdealGas gas;
  SteinbergGuinan sg;
  VerModel ver;
  PAlphaMaterial palpha;  // P-alpha (docs/palpha.md): the model and its von Mises strength
  std::vector<ExtraVariable> vars;  // the material's extra variables, one column per cell
  int nxv() const { return static_cast<int>(vars.size()); }
};

/// The deck's materials in the order of their eos lines; `vp_file` is the VP_data path for
/// VER materials. Throws DeckError.
std::vector<Material> build_materials(const Deck& deck, const std::string& vp_file);

/// Index of the material with deck number `id` (-1 when none).
int material_index(const std::vector<Material>& materials, int id);

}  // namespace ver::hydro
