#include "driver_stub/hydro/materials/material.hpp"

#include <cctype>

#include "driver_stub/hydro/materials/material_kind.hpp"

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
    const EpEntry* ep = find_ep(deck, e.id);
    m.name = lowered(e.kind->output_name(e, ep));
    for (const auto& other : out)
      if (other.name == m.name) m.name += std::to_string(m.id);
    m.model = e.kind->build(deck, e, ep, vp_file);
    m.model->set_name(m.name);
    m.vars = m.model->variables();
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
