#include "ep_module/material.hpp"

#include <fmt/format.h>

namespace ver {

eos::MixtureIsv Material::initial_isv() const {
  eos::MixtureIsv isv;
  isv.c = dc.c_init;
  isv.theta = dc.theta_init;
  return isv;
}

eos::MixtureConstants eos_constants(const VerInput& in, const GlobalConstants& gc,
                                    const DerivedConstants& dc) {
  eos::MixtureConstants k;
  k.gas.rho0 = dc.rho0g;
  k.gas.gamma = in[Key::GAMG];
  k.gas.cv = dc.cvg;
  k.gas.T0 = gc.T0;
  k.solid.rho0 = in[Key::RHOS];
  k.solid.a0 = in[Key::C0S];
  k.solid.b0 = in[Key::B0S];
  k.solid.alpha = in[Key::ALF];
  k.solid.beta = in[Key::BET];
  k.solid.gamma = in[Key::GAMS];
  k.solid.cv = in[Key::CVS];
  k.solid.T0 = gc.T0;
  k.solid.p0 = gc.p0;
  return k;
}

MaterialResult make_material(const MaterialRecord& record, std::optional<YieldFitForm> form) {
  MaterialResult out;
  out.errors = validate(record);
  if (!out.errors.empty()) return out;
  MaterialOptions options = record.options;
  if (form) options.fit = *form;
  DerivedResult derived = derive(record.input, options.fit);
  for (Diagnostic& d : derived.errors) {
    d.file = record.file;
    d.line = record.first_line;
    for (const KeyInfo& k : kKeys)
      if (k.name == d.key) d.line = record.key_line[index(k.key)];
  }
  if (!derived.errors.empty()) {
    out.errors = std::move(derived.errors);
    return out;
  }
  Material m;
  m.name = record.name;
  m.input = record.input;
  m.gc = global_constants(record.input);
  m.dc = derived.dc;
  m.eos = eos_constants(m.input, m.gc, m.dc);
  m.options = options;
  out.material = std::move(m);
  return out;
}

MaterialResult load_material(const std::filesystem::path& vp_data, std::string_view name,
                             std::optional<YieldFitForm> form) {
  const VpData data = read_vp_data(vp_data);
  if (!data.ok()) return {std::nullopt, data.errors};
  const MaterialRecord* record = data.find(name);
  if (record == nullptr) {
    std::string known;
    for (const auto& m : data.materials) known += (known.empty() ? "" : ", ") + m.name;
    return {std::nullopt,
            {{vp_data.string(), 0, "",
              fmt::format("material '{}' is not in the file (it has: {})", name, known)}}};
  }
  return make_material(*record, form);
}

}  // namespace ver
