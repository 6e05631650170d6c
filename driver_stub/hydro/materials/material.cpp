#include "driver_stub/hydro/materials/material.hpp"

#include <cctype>

#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

namespace {

std::string lowered(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

const EpEntry* find_ep(const Deck& d, int id) {
  for (const auto& ep : d.ep)
    if (ep.id == id) return &ep;
  return nullptr;
}

}  // namespace

std::vector<Material> build_materials(const Deck& deck, const std::string& vp_file) {
  std::vector<Material> out;
  for (const EosEntry& e : deck.eos) {
    Material m;
    m.id = e.id;
    m.eos = e.kind;
    m.name = lowered(e.name);
    const EpEntry* ep = find_ep(deck, e.id);
    switch (e.kind) {
      case EosKind::kMieGruneisen:
        m.mg = MieGruneisen(e.mg);
        if (ep != nullptr && ep->kind == EpKind::kSteinbergGuinan) {
          m.strength = StrengthKind::kSteinbergGuinan;
          m.sg = SteinbergGuinan(ep->sg, e.mg.rho0);
          m.vars.push_back(
              ExtraVariable{"equivalent plastic strain", "EQPS", Advect::kMass, 1, 0.0});
        }
        break;
      case EosKind::kIdealGas:
        m.gas = IdealGas(e.gas);
        if (ep != nullptr)
          deck_fail(deck.file, ep->line, "matep", "an ideal gas has no strength model");
        break;
      case EosKind::kVer:
        m.strength = StrengthKind::kVer;
        m.name = lowered(ep->name);
        m.ver.setup(deck.file, e, *ep, vp_file);
        m.vars = m.ver.variables();
        break;
      case EosKind::kPAlpha:
        m.palpha = make_p_alpha(deck.file, e, ep, vp_file);
        if (ep != nullptr) m.strength = StrengthKind::kVonMises;
        // the solid volume fraction 1/alpha, volume-weighted: the remap then conserves the
        // solid volume, so that alpha rho = (mass) / (solid volume) stays consistent
        m.vars.push_back(ExtraVariable{"solid volume fraction 1/alpha", "PHIS", Advect::kVolume, 1,
                                       1.0 / m.palpha.model.alpha0()});
        break;
    }
    for (const auto& other : out)
      if (other.name == m.name) m.name += std::to_string(m.id);
    out.push_back(std::move(m));
  }
  return out;
}

int material_index(const std::vector<Material>& materials, int id) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].id == id) return static_cast<int>(i);
  return -1;
}

}  // namespace ver::hydro
