#include "api/ver.hpp"

#include <fmt/format.h>

#include "eos_module/hugoniot.hpp"
#include "eos_module/mixture.hpp"
#include "ep_module/material.hpp"
#include "ep_module/update.hpp"
#include "ep_module/vp_data.hpp"
#include "ep_module/vp_keys.hpp"
#include "ep_module/vp_options.hpp"

namespace ver::api {

struct Material::Impl {
  ver::Material material;
  UpdateConstants constants;
};

namespace {

EosState from(const eos::MixturePoint& m) {
  EosState s;
  s.ok = m.status == eos::EosStatus::kOk;
  s.status = eos::describe(m.status);
  s.code = static_cast<int>(m.status);
  s.iterations = m.iterations;
  s.rho = m.rho;
  s.e = m.e;
  s.S = m.S;
  s.p = m.mix.p;
  s.T = m.mix.T;
  s.cs = m.cs;
  s.dp_drho_T = m.mix.dp_drho_T;
  s.dp_dT_rho = m.mix.dp_dT_rho;
  s.de_drho_T = m.mix.de_drho_T;
  s.de_dT_rho = m.mix.de_dT_rho;
  s.p_gas = m.gas.p;
  s.T_gas = m.gas.T;
  s.p_solid = m.solid.p;
  s.T_solid = m.solid.T;
  s.rho_gas = m.phases.rho1;
  s.rho_solid = m.phases.rho2;
  return s;
}

/// load_material with `values` replacing keys of the row before it is checked.
MaterialResult with_values(const std::filesystem::path& vp_data, std::string_view name,
                           const std::vector<std::pair<std::string, double>>& values) {
  const VpData data = read_vp_data(vp_data);
  if (!data.ok()) return {std::nullopt, data.errors};
  const MaterialRecord* found = data.find(name);
  if (found == nullptr) return load_material(vp_data, name);  // its message lists the rows
  MaterialRecord record = *found;
  for (const auto& [key, v] : values) {
    const KeyInfo* info = nullptr;
    for (const KeyInfo& k : kKeys)
      if (k.name == key) info = &k;
    if (info == nullptr)
      return {
          std::nullopt,
          {{vp_data.string(), 0, key,
            fmt::format("'{}' is not a VP_data key (the values replace keys of the row)", key)}}};
    record.input[info->key] = v;
  }
  return make_material(record, std::nullopt);
}

}  // namespace

Material::Material(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

std::optional<Material> Material::load(const std::filesystem::path& vp_data, std::string_view name,
                                       std::string* error) {
  return load(vp_data, name, {}, error);
}

std::optional<Material> Material::load(const std::filesystem::path& vp_data, std::string_view name,
                                       const std::vector<std::pair<std::string, double>>& values,
                                       std::string* error) {
  MaterialResult r =
      values.empty() ? load_material(vp_data, name) : with_values(vp_data, name, values);
  if (!r.material) {
    if (error != nullptr) *error = format_all(r.errors);
    return std::nullopt;
  }
  auto impl = std::make_shared<Impl>();
  impl->material = std::move(*r.material);
  impl->constants = update_constants(impl->material);
  return Material(std::move(impl));
}

const std::string& Material::name() const {
  return impl_->material.name;
}

std::optional<double> Material::parameter(std::string_view key) const {
  const ver::Material& m = impl_->material;
  for (const KeyInfo& k : kKeys)
    if (k.name == key) return m.input[k.key];
  if (const auto option = find_option(key)) {
    const ModelLevels& l = m.options.levels;
    switch (*option) {
      case OptionKey::STRENGTH:
        return l.strength ? 1.0 : 0.0;
      case OptionKey::HEATX:
        return static_cast<double>(static_cast<int>(l.heat));
      case OptionKey::COMPACT:
        return static_cast<double>(static_cast<int>(l.compaction));
      case OptionKey::YFIT:
        return m.options.fit == YieldFitForm::kSelfConsistent ? 1.0 : 0.0;
      case OptionKey::NTOL:
        return l.solver.tolerance;
      case OptionKey::NMAXIT:
        return static_cast<double>(l.solver.max_iterations);
      case OptionKey::FRAME:
        return l.frame_entropy ? 1.0 : 0.0;
    }
  }
  return std::nullopt;
}

std::vector<std::string> Material::parameter_names() {
  std::vector<std::string> out;
  for (const KeyInfo& k : kKeys) out.emplace_back(k.name);
  for (const OptionInfo& o : kOptions) out.emplace_back(o.name);
  return out;
}

CeIsv Material::initial_state() const {
  const ver::Material& m = impl_->material;
  CeIsv isv;
  static_cast<eos::MixtureIsv&>(isv) = m.initial_isv();
  isv.rho_old = m.input[Key::RHO];
  return isv;
}

EosState Material::energy_form(double rho, double e, const eos::MixtureIsv& isv) const {
  const ver::Material& m = impl_->material;
  return from(eos::energy_form(m.eos, rho, e, isv, m.options.levels.solver));
}

EosState Material::temperature_form(double rho, double T, const eos::MixtureIsv& isv) const {
  const ver::Material& m = impl_->material;
  return from(eos::temperature_form(m.eos, rho, T, isv, m.options.levels.solver));
}

CellResult Material::update(const CellInput& in, CeIsv& isv) const {
  const ver::CellInput cell{in.D, in.dt, in.rho_new, in.p_old};
  const ver::CellResult r =
      update_cell(impl_->constants, impl_->material.options.levels, cell, isv);
  CellResult out;
  out.ok = r.status == UpdateStatus::kOk;
  out.status = describe(r.status);
  out.code = static_cast<int>(r.status);
  out.s = r.s;
  out.usm = r.usm;
  out.entropy_production = r.entropy_production;
  out.compaction_iterations = r.compaction_iterations;
  out.heat_iterations = r.heat_iterations;
  out.strength_iterations = r.strength_iterations;
  return out;
}

std::vector<HugoniotPoint> Material::hugoniot(HugoniotKind kind, double p_min, double p_max,
                                              int n) const {
  const ver::Material& m = impl_->material;
  const eos::HugoniotKind k =
      kind == HugoniotKind::kSolid ? eos::HugoniotKind::kSolid : eos::HugoniotKind::kPte;
  const eos::HugoniotOrigin start = eos::origin(m.eos, k, m.input[Key::RHO], m.dc.c_init);
  const std::vector<eos::HugoniotPoint> points =
      n == 1 ? std::vector<eos::HugoniotPoint>{eos::hugoniot_point(m.eos, start, p_min,
                                                                   m.options.levels.solver)}
             : eos::hugoniot(m.eos, start, p_min, p_max, n, m.options.levels.solver);
  std::vector<HugoniotPoint> out;
  for (const eos::HugoniotPoint& h : points) {
    out.push_back({h.status == eos::EosStatus::kOk, h.p, h.rho, h.Us, h.up, h.T, h.e, h.theta,
                   h.rho2, static_cast<int>(h.status)});
  }
  return out;
}

}  // namespace ver::api
