// The host's materials as the deck made them: each one a HostMaterial of a registered kind
// (material_kind.hpp; built in: copper with Mie-Grueneisen and optional Steinberg-Guinan, ideal
// gas, VER through the hooks, the P-alpha comparator with optional von Mises). Void is not a
// material: it is the part of a cell no material fills. The host calls a material once per
// span of cells, never per cell.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "driver_stub/hydro/input/deck.hpp"
#include "driver_stub/hydro/materials/host_material.hpp"

namespace ver::hydro {

struct Material {
  int id = 0;        // the deck's material number
  std::string name;  // output name ("copper", "sand")
  std::shared_ptr<HostMaterial> model;
  std::vector<ExtraVariable> vars;  // the material's extra variables, one column per cell
  int nxv() const { return static_cast<int>(vars.size()); }
};

/// The deck's materials in the order of their eos lines; `vp_file` is the VP_data path for
/// the kinds that read it. Throws DeckError.
std::vector<Material> build_materials(const Deck& deck, const std::string& vp_file);

/// Index of the material with deck number `id` (-1 when none).
int material_index(const std::vector<Material>& materials, int id);

}  // namespace ver::hydro
