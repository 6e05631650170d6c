// The Python module ver_model._core (pybind11) on NumPy arrays. The parameters, the EOS, the
// Hugoniots and the cell update go through the library's public C++ API (api/ver.hpp). The
// material point goes through the point driver (driver_stub/point, library ver_point), which
// is a driver, not part of the library's API: it takes the library's internal ver::Material,
// so the module also builds that one from the same row (docs/python.md). Model units: g/cm3,
// kJ/g = (km/s)^2, K, GPa, km/s; times in s.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "api/ver.hpp"
#include "driver_stub/point/integrator.hpp"
#include "driver_stub/point/path.hpp"
#include "driver_stub/point/path_file.hpp"
#include "driver_stub/point/path_settings.hpp"
#include "driver_stub/point/state.hpp"
#include "driver_stub/version.hpp"
#include "ep_module/diagnostic.hpp"
#include "ep_module/material.hpp"
#include "ep_module/vp_data.hpp"
#include "ep_module/vp_keys.hpp"

namespace py = pybind11;

namespace {

constexpr double kSecond = 1e5;  // model time unit 10 us: 1 s = 1e5 model units

struct EosRow {
  double rho, e, p, T, cs, T1, T2, p1, p2, rho1, rho2, theta;
  std::int32_t status;
};

struct HugoniotRow {
  double p, rho, Us, up, T, theta, e, rho2;
  std::int32_t status;
};

struct PointRow {
  std::int32_t segment;
  double t, rho, e, S, p, sigma11, sigma22, sigma33, theta, chi, T1, T2, p1, p2, D11, eps11;
};

/// A VP_data row: the public API's material, and the internal one the point driver needs.
struct PyMaterial {
  ver::api::Material api;
  ver::Material core;
};

PyMaterial load(const std::string& vp_data, const std::string& name,
                const std::map<std::string, double>& values) {
  const std::vector<std::pair<std::string, double>> list(values.begin(), values.end());
  std::string error;
  std::optional<ver::api::Material> api = ver::api::Material::load(vp_data, name, list, &error);
  if (!api) throw std::invalid_argument(error);
  // The point driver's material: the same row with the same values (checked above).
  const ver::VpData data = ver::read_vp_data(vp_data);
  ver::MaterialRecord record = *data.find(name);
  for (const auto& [key, v] : values)
    for (const auto& info : ver::kKeys)
      if (info.name == key) record.input[info.key] = v;
  ver::MaterialResult core = ver::make_material(record, std::nullopt);
  if (!core.material) throw std::invalid_argument(ver::format_all(core.errors));
  return PyMaterial{std::move(*api), std::move(*core.material)};
}

py::dict params(const PyMaterial& m) {
  py::dict d;
  for (const std::string& key : ver::api::Material::parameter_names())
    d[py::str(key)] = *m.api.parameter(key);
  return d;
}

ver::eos::MixtureIsv isv_of(const PyMaterial& m, std::optional<double> theta,
                            std::optional<double> chi, std::optional<double> c) {
  ver::eos::MixtureIsv isv = m.api.initial_state();
  if (theta) isv.theta = *theta;
  if (chi) isv.chi = *chi;
  if (c) isv.c = *c;
  return isv;
}

EosRow eos_row(const ver::api::EosState& s, const ver::eos::MixtureIsv& isv) {
  return EosRow{s.rho,   s.e,       s.p,       s.T,         s.cs,      s.T_gas, s.T_solid,
                s.p_gas, s.p_solid, s.rho_gas, s.rho_solid, isv.theta, s.code};
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<EosRow> eos_on(const PyMaterial& m, const Array& rho, const Array& x,
                           std::optional<double> theta, std::optional<double> chi,
                           std::optional<double> c, bool energy) {
  if (rho.size() != x.size())
    throw std::invalid_argument("rho and the second array differ in size");
  const ver::eos::MixtureIsv isv = isv_of(m, theta, chi, c);
  py::array_t<EosRow> out(rho.size());
  auto o = out.mutable_unchecked<1>();
  const double* r = rho.data();
  const double* v = x.data();
  for (py::ssize_t i = 0; i < rho.size(); ++i)
    o(i) = eos_row(
        energy ? m.api.energy_form(r[i], v[i], isv) : m.api.temperature_form(r[i], v[i], isv), isv);
  return out;
}

py::array_t<HugoniotRow> hugoniot(const PyMaterial& m, const std::string& kind, double pmin,
                                  double pmax, int points) {
  if (kind != "pte" && kind != "solid") throw std::invalid_argument("kind is 'pte' or 'solid'");
  if (!(pmin > 0.0 && pmax > pmin && points >= 2))
    throw std::invalid_argument("need 0 < pmin < pmax and points >= 2");
  const auto k =
      kind == "solid" ? ver::api::HugoniotKind::kSolid : ver::api::HugoniotKind::kMixture;
  const std::vector<ver::api::HugoniotPoint> curve = m.api.hugoniot(k, pmin, pmax, points);
  py::array_t<HugoniotRow> out(static_cast<py::ssize_t>(curve.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const auto& h = curve[i];
    o(static_cast<py::ssize_t>(i)) =
        HugoniotRow{h.p, h.rho, h.Us, h.up, h.T, h.theta, h.e, h.rho_solid, h.code};
  }
  return out;
}

/// The rows of the point driver along `path`.
py::array_t<PointRow> run_point(const PyMaterial& m, const ver::point::Path& path) {
  std::vector<PointRow> rows;
  const ver::point::RunResult r =
      ver::point::run_path(m.core, path, [&](const ver::point::Row& row) {
        const ver::point::PointState& st = *row.state;
        const ver::Sym6 sigma = ver::point::stress(st);
        rows.push_back(PointRow{row.segment, st.t / kSecond, st.rho, st.e, st.eos.S, st.eos.mix.p,
                                sigma[0], sigma[1], sigma[2], st.isv.theta, st.isv.chi,
                                st.eos.gas.T, st.eos.solid.T, st.eos.gas.p, st.eos.solid.p,
                                st.D[0] * kSecond, st.strain[0]});
      });
  if (!r.ok) throw std::runtime_error(r.error);
  py::array_t<PointRow> out(static_cast<py::ssize_t>(rows.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < rows.size(); ++i) o(static_cast<py::ssize_t>(i)) = rows[i];
  return out;
}

/// Settings of the path ("tolerance", "dt", "strength", ...: the keys of a path file), each
/// value as its text.
void apply_settings(ver::point::Path& path, const std::map<std::string, std::string>& settings) {
  for (const auto& [key, value] : settings) {
    const ver::point::SettingResult r = ver::point::apply_setting(path, key, value);
    if (r.outcome == ver::point::SettingOutcome::kUnknownKey)
      throw std::invalid_argument(
          fmt::format("'{}' is not a path setting (allowed: {})", key, ver::point::setting_keys()));
    if (r.outcome == ver::point::SettingOutcome::kBadValue)
      throw std::invalid_argument(fmt::format("{}: {}", key, r.message));
  }
}

/// One segment from the arguments, as `ver point --KIND --rate ... --to-density ...`.
py::array_t<PointRow> point_segment(const PyMaterial& m, const std::string& kind,
                                    std::optional<double> rate, std::optional<double> to_density,
                                    std::optional<double> to_strain, std::optional<double> duration,
                                    std::optional<double> pressure, double ramp,
                                    const std::map<std::string, std::string>& settings) {
  ver::point::Segment s;
  const auto k = ver::point::path_kind_from(kind);
  if (!k)
    throw std::invalid_argument(fmt::format(
        "'{}' is not a path kind (allowed: uniaxial_strain, uniaxial_stress, hydrostatic, "
        "constant_pressure)",
        kind));
  s.kind = *k;
  const int ends =
      int{to_density.has_value()} + int{to_strain.has_value()} + int{duration.has_value()};
  if (ends != 1) throw std::invalid_argument("give exactly one of to_density, to_strain, duration");
  s.end = to_density  ? ver::point::EndKind::kDensity
          : to_strain ? ver::point::EndKind::kStrain
                      : ver::point::EndKind::kDuration;
  s.end_value = to_density ? *to_density : to_strain ? *to_strain : *duration;
  if (s.kind == ver::point::PathKind::kConstantPressure) {
    if (rate) throw std::invalid_argument("constant_pressure takes no rate (it is solved)");
    if (!pressure) throw std::invalid_argument("constant_pressure needs pressure (GPa)");
    s.pressure = *pressure;
    s.ramp = ramp;
  } else {
    if (pressure || ramp != 0.0)
      throw std::invalid_argument("pressure and ramp belong to constant_pressure");
    if (!rate) throw std::invalid_argument(fmt::format("{} needs rate (1/s)", kind));
    s.rate = *rate;
  }
  const auto bad = ver::point::check_segment(s, "");
  if (!bad.empty()) throw std::invalid_argument(ver::format_all(bad));
  ver::point::Path path;
  path.source = "python";
  path.segments.push_back(s);
  apply_settings(path, settings);
  return run_point(m, path);
}

/// A whole path in the path-file format (docs/point.md), from its text or from a file.
py::array_t<PointRow> point_path(const PyMaterial& m, std::optional<std::string> text,
                                 std::optional<std::string> file,
                                 const std::map<std::string, std::string>& settings) {
  if (text.has_value() == file.has_value())
    throw std::invalid_argument("give one of text (a path) and file (a path file)");
  ver::point::PathFileResult r =
      text ? ver::point::parse_path_file(*text, "<text>") : ver::point::read_path_file(*file);
  if (!r.path) throw std::invalid_argument(ver::format_all(r.errors));
  apply_settings(*r.path, settings);
  return run_point(m, *r.path);
}

py::array_t<double> to_array(const double* v, std::size_t n) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}

template <std::size_t N>
std::array<double, N> fixed(const py::dict& d, const char* key) {
  const auto v = d[key].cast<std::vector<double>>();
  if (v.size() != N) throw std::invalid_argument(fmt::format("state['{}'] has {} values", key, N));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

/// The 15 extra variables of a cell as a dict (and back).
py::dict state_dict(const ver::CeIsv& isv) {
  py::dict d;
  d["e"] = to_array(isv.e.data(), 5);
  d["c"] = isv.c;
  d["theta"] = isv.theta;
  d["chi"] = isv.chi;
  d["lambda"] = to_array(isv.lambda.data(), 5);
  d["rho_old"] = isv.rho_old;
  d["S_old"] = isv.S_old;
  return d;
}

ver::CeIsv state_of(const py::dict& d) {
  for (const char* key : {"e", "c", "theta", "chi", "lambda", "rho_old", "S_old"})
    if (!d.contains(key))
      throw std::invalid_argument(fmt::format(
          "state needs '{}' (the 15 extra variables: e, c, theta, chi, lambda, rho_old, S_old)",
          key));
  ver::CeIsv isv;
  isv.e = fixed<5>(d, "e");
  isv.c = d["c"].cast<double>();
  isv.theta = d["theta"].cast<double>();
  isv.chi = d["chi"].cast<double>();
  isv.lambda = fixed<5>(d, "lambda");
  isv.rho_old = d["rho_old"].cast<double>();
  isv.S_old = d["S_old"].cast<double>();
  return isv;
}

/// The reference state of the cell (api initial_state) with its pressure.
py::dict initial_state(const PyMaterial& m) {
  const ver::CeIsv isv = m.api.initial_state();
  py::dict d = state_dict(isv);
  d["p"] = m.api.energy_form(isv.rho_old, 0.0, isv).p;
  return d;
}

/// One constitutive update of a cell (Material::update of api/ver.hpp) from `state` (default:
/// the reference state) with the pressure at n `p_old` (default: the reference pressure).
py::dict update_cell(const PyMaterial& m, const std::array<double, 6>& D_per_s, double dt_s,
                     double rho_new, std::optional<py::dict> state, std::optional<double> p_old) {
  if (state && !p_old) throw std::invalid_argument("a start state needs its p_old (GPa)");
  ver::CeIsv isv = state ? state_of(*state) : m.api.initial_state();
  ver::api::CellInput in;
  for (int i = 0; i < 6; ++i) in.D[i] = D_per_s[i] / kSecond;  // 1/s -> 1/(10 us)
  in.dt = dt_s * kSecond;
  in.rho_new = rho_new;
  in.p_old = p_old ? *p_old : m.api.energy_form(isv.rho_old, 0.0, isv).p;
  const ver::api::CellResult r = m.api.update(in, isv);
  py::dict out;
  out["status"] = r.code;
  out["message"] = r.status;
  out["s"] = to_array(r.s.data(), 6);
  out["usm"] = r.usm;
  out["entropy_production"] = r.entropy_production;
  out["iterations"] =
      py::make_tuple(r.compaction_iterations, r.heat_iterations, r.strength_iterations);
  out["state"] = state_dict(isv);
  out["e"] = to_array(isv.e.data(), 5);
  out["lambda"] = to_array(isv.lambda.data(), 5);
  out["c"] = isv.c;
  out["theta"] = isv.theta;
  out["chi"] = isv.chi;
  return out;
}

/// N updates in one call, the library's own loop: step i takes rho_new[i] and p_old[i]; between
/// steps the density store rho_old = rho_new[i] is done (S_old is left: no EOS is called).
/// Returns the deviators (N x 6, GPa), the entropy productions and the final state; stops at
/// the first failed step (its index in "failed", else -1).
py::dict update_cell_steps(const PyMaterial& m, const std::array<double, 6>& D_per_s, double dt_s,
                           const Array& rho_new, const Array& p_old,
                           std::optional<py::dict> state) {
  if (rho_new.size() != p_old.size())
    throw std::invalid_argument("rho_new and p_old differ in size");
  ver::CeIsv isv = state ? state_of(*state) : m.api.initial_state();
  ver::api::CellInput in;
  for (int i = 0; i < 6; ++i) in.D[i] = D_per_s[i] / kSecond;
  in.dt = dt_s * kSecond;
  const py::ssize_t n = rho_new.size();
  py::array_t<double> s({n, py::ssize_t{6}});
  py::array_t<double> production(n);
  auto so = s.mutable_unchecked<2>();
  auto po = production.mutable_unchecked<1>();
  py::ssize_t failed = -1;
  for (py::ssize_t i = 0; i < n; ++i) {
    in.rho_new = rho_new.data()[i];
    in.p_old = p_old.data()[i];
    const ver::api::CellResult r = m.api.update(in, isv);
    if (!r.ok) {
      failed = i;
      break;
    }
    for (py::ssize_t j = 0; j < 6; ++j) so(i, j) = r.s[static_cast<std::size_t>(j)];
    po(i) = r.entropy_production;
    isv.rho_old = in.rho_new;
  }
  py::dict out;
  out["s"] = s;
  out["entropy_production"] = production;
  out["state"] = state_dict(isv);
  out["failed"] = failed;
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, mod) {
  PYBIND11_NUMPY_DTYPE(EosRow, rho, e, p, T, cs, T1, T2, p1, p2, rho1, rho2, theta, status);
  PYBIND11_NUMPY_DTYPE(HugoniotRow, p, rho, Us, up, T, theta, e, rho2, status);
  PYBIND11_NUMPY_DTYPE(PointRow, segment, t, rho, e, S, p, sigma11, sigma22, sigma33, theta, chi,
                       T1, T2, p1, p2, D11, eps11);
  mod.doc() =
      "The VER two-phase porous material model: the library's C++ API (api/ver.hpp) and the "
      "material-point driver (ver_point).";
  mod.attr("__version__") = std::string(ver::build_version());
  mod.attr("commit") = std::string(ver::build_commit());
  py::class_<PyMaterial>(mod, "Material",
                         "A VP_data row with its derived constants (docs/vp_data.md).")
      .def(py::init(&load), py::arg("vp_data"), py::arg("name"),
           py::arg("values") = std::map<std::string, double>{},
           "Material(vp_data, name, values={}): row `name` of the VP_data file; `values` "
           "replaces keys of the row (e.g. {'PSI00': 300.0}) before the validation and the "
           "derived constants.")
      .def_property_readonly("name", [](const PyMaterial& m) { return m.api.name(); })
      .def("params", &params,
           "The row's 27 input values and its 7 options (STRENGTH ... FRAME, with their "
           "defaults) by key, in model input units (cm, g, 10 us, K; docs/vp_data.md).");
  mod.def(
      "eos_energy",
      [](const PyMaterial& m, const Array& rho, const Array& e, std::optional<double> theta,
         std::optional<double> chi,
         std::optional<double> c) { return eos_on(m, rho, e, theta, chi, c, true); },
      py::arg("material"), py::arg("rho"), py::arg("e"), py::arg("theta") = py::none(),
      py::arg("chi") = py::none(), py::arg("c") = py::none(),
      "EOS in the energy form (eq. 6-8) on 1D arrays rho (g/cm3) and e (kJ/g) at fixed extra "
      "variables (default: the material's initial theta, chi = 0, c). Returns a structured "
      "array: rho g/cm3, e kJ/g, p GPa, T K (mixture), cs km/s, T1 T2 K (gas, solid), p1 p2 "
      "GPa, rho1 rho2 g/cm3, theta, status (0 ok).");
  mod.def(
      "eos_temperature",
      [](const PyMaterial& m, const Array& rho, const Array& T, std::optional<double> theta,
         std::optional<double> chi,
         std::optional<double> c) { return eos_on(m, rho, T, theta, chi, c, false); },
      py::arg("material"), py::arg("rho"), py::arg("T"), py::arg("theta") = py::none(),
      py::arg("chi") = py::none(), py::arg("c") = py::none(),
      "EOS in the temperature form on 1D arrays rho (g/cm3) and T (K, the mixture (T1 + T2) / "
      "2); the fields of eos_energy.");
  mod.def("hugoniot", &hugoniot, py::arg("material"), py::arg("kind") = "pte",
          py::arg("pmin") = 0.01, py::arg("pmax") = 60.0, py::arg("points") = 200,
          "The PTE Hugoniot of the porous mixture (kind='pte') or of the solid ('solid') at "
          "log-spaced pressures: p GPa, rho g/cm3, Us up km/s, T K, theta, e kJ/g, rho2 g/cm3, "
          "status (0 ok).");
  mod.def("point_segment", &point_segment, py::arg("material"), py::arg("kind"),
          py::arg("rate") = py::none(), py::arg("to_density") = py::none(),
          py::arg("to_strain") = py::none(), py::arg("duration") = py::none(),
          py::arg("pressure") = py::none(), py::arg("ramp") = 0.0,
          py::arg("settings") = std::map<std::string, std::string>{},
          "The material point along one segment, as `ver point --KIND` (docs/point.md): kind "
          "uniaxial_strain, uniaxial_stress, hydrostatic or constant_pressure; rate 1/s; one end "
          "to_density g/cm3, to_strain (axial log strain) or duration s; pressure GPa and ramp s "
          "for constant_pressure; settings: path-file settings by key (tolerance, dt, control, "
          "strength, heat, compaction, ...) as text. Returns one row per accepted step (the "
          "initial state first): segment, t s, rho g/cm3, e kJ/g, S kJ/(g K), p GPa, sigma11 "
          "sigma22 sigma33 GPa (tension positive), theta, chi kJ/(g K), T1 T2 K, p1 p2 GPa, D11 "
          "1/s, eps11. Raises RuntimeError when a step fails.");
  mod.def("point_path", &point_path, py::arg("material"), py::arg("text") = py::none(),
          py::arg("file") = py::none(), py::arg("settings") = std::map<std::string, std::string>{},
          "The material point along a whole path in the path-file format of `ver point --path` "
          "(docs/point.md: settings and segments, one per line), from its text or a file; the "
          "rows of point_segment.");
  mod.def("initial_state", &initial_state, py::arg("material"),
          "The cell's reference state (api initial_state): the 15 extra variables e (5, cm3/g), "
          "c, theta, chi kJ/(g K), lambda (5, cm3/g), rho_old g/cm3, S_old kJ/(g K), and its "
          "pressure p GPa.");
  mod.def("update_cell", &update_cell, py::arg("material"), py::arg("D"), py::arg("dt"),
          py::arg("rho_new"), py::arg("state") = py::none(), py::arg("p_old") = py::none(),
          "One Lagrangian constitutive update of a cell (api Material::update, docs/update.md): "
          "velocity gradient D (6 values 11 22 33 12 23 31, 1/s), step dt (s), density at n+1 "
          "rho_new (g/cm3), from `state` (the 15 extra variables at n, a dict as "
          "initial_state or a previous result's 'state'; default the reference state) with the "
          "mixture pressure at n p_old (GPa; needed with a state). Returns a dict: status (0 "
          "ok) and message, s (stress deviator at n+1, 6 values, GPa), usm (GPa), "
          "entropy_production (kJ/(g K)), iterations (compaction, heat, strength), state (the "
          "15 variables at n+1; rho_old and S_old as given: the host's post-EOS store), and "
          "e, lambda, c, theta, chi at n+1.");
  mod.def("update_cell_steps", &update_cell_steps, py::arg("material"), py::arg("D"), py::arg("dt"),
          py::arg("rho_new"), py::arg("p_old"), py::arg("state") = py::none(),
          "N updates of one cell in one call: step i with density rho_new[i] (g/cm3) and "
          "pressure at n p_old[i] (GPa), D (1/s) and dt (s) as update_cell; rho_old = "
          "rho_new[i] is stored between steps (S_old is left). Returns a dict: s (N x 6, GPa), "
          "entropy_production (N, kJ/(g K)), state (the 15 variables after the last step), "
          "failed (index of the first failed step, else -1).");
}
