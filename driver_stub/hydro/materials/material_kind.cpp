#include "driver_stub/hydro/materials/material_kind.hpp"

#include <fmt/format.h>

#include <cctype>

#include "driver_stub/hydro/materials/registry.hpp"

namespace ver::hydro {

namespace {

bool same_word(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::vector<const MaterialKind*>& kinds() {
  static std::vector<const MaterialKind*> all = builtin_material_kinds();
  return all;
}

}  // namespace

std::shared_ptr<const MaterialKeys> MaterialKind::read_ep(Cursor& in, const Token& model,
                                                          const Token& /*name*/,
                                                          std::set<std::string>& /*given*/) const {
  in.unknown(model, "epdata", "a strength model of the material's kind");
}

const std::vector<const MaterialKind*>& material_kinds() {
  return kinds();
}

RegisterMaterialKind::RegisterMaterialKind(const MaterialKind& kind) {
  kinds().push_back(&kind);
}

const MaterialKind* kind_of_eos_model(std::string_view word) {
  for (const MaterialKind* k : kinds())
    for (const std::string_view w : k->eos_models())
      if (same_word(w, word)) return k;
  return nullptr;
}

const MaterialKind* kind_of_ep_model(std::string_view word) {
  for (const MaterialKind* k : kinds())
    for (const std::string_view w : k->ep_models())
      if (same_word(w, word)) return k;
  return nullptr;
}

std::string eos_model_list() {
  std::string out;
  for (const MaterialKind* k : kinds())
    out += fmt::format("{}{}", out.empty() ? "" : ", ", k->eos_models().front());
  return out;
}

std::string ep_model_list() {
  std::string out;
  for (const MaterialKind* k : kinds())
    if (!k->ep_models().empty())
      out += fmt::format("{}{}", out.empty() ? "" : ", ", k->ep_models().front());
  return out;
}

bool deck_needs_vp_data(const Deck& d) {
  for (const auto& e : d.eos)
    if (e.kind->needs_vp_data()) return true;
  return false;
}

}  // namespace ver::hydro
