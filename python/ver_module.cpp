// The Python module ver_model._core (pybind11): the library's C++ API (ver_static, ver_point)
// on NumPy arrays. Model units: g/cm3, kJ/g = (km/s)^2, K, GPa, km/s; times in s.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "driver_stub/point/integrator.hpp"
#include "driver_stub/point/path.hpp"
#include "driver_stub/point/path_file.hpp"
#include "driver_stub/point/state.hpp"
#include "driver_stub/version.hpp"
#include "eos_module/hugoniot.hpp"
#include "eos_module/mixture.hpp"
#include "ep_module/diagnostic.hpp"
#include "ep_module/material.hpp"
#include "ep_module/update.hpp"
#include "ep_module/vp_data.hpp"
#include "ep_module/vp_keys.hpp"

namespace py = pybind11;

namespace {

struct EosRow {
  double rho, e, p, T, cs, T1, T2, p1, p2, rho1, rho2, theta;
  std::int32_t status;
};

struct HugoniotRow {
  double p, rho, Us, up, T, theta, e, rho2;
  std::int32_t status;
};

struct PointRow {
  double t, rho, e, p, sigma11, theta, T1, T2;
};

/// A VP_data row, with optional values replacing the file's (by key name).
ver::Material load(const std::string& vp_data, const std::string& name,
                   const std::map<std::string, double>& values) {
  const ver::VpData data = ver::read_vp_data(vp_data);
  if (!data.ok()) throw std::invalid_argument(ver::format_all(data.errors));
  const ver::MaterialRecord* found = data.find(name);
  if (found == nullptr)
    throw std::invalid_argument(fmt::format("{}: no material '{}'", vp_data, name));
  ver::MaterialRecord record = *found;
  for (const auto& [key, v] : values) {
    bool known = false;
    for (const auto& info : ver::kKeys)
      if (info.name == key) {
        record.input[info.key] = v;
        known = true;
      }
    if (!known) throw std::invalid_argument(fmt::format("'{}' is not a VP_data key", key));
  }
  ver::MaterialResult r = ver::make_material(record, std::nullopt);
  if (!r.material) throw std::invalid_argument(ver::format_all(r.errors));
  return std::move(*r.material);
}

py::dict params(const ver::Material& m) {
  py::dict d;
  for (const auto& info : ver::kKeys) d[py::str(std::string(info.name))] = m.input[info.key];
  return d;
}

ver::eos::MixtureIsv isv_of(const ver::Material& m, std::optional<double> theta,
                            std::optional<double> chi, std::optional<double> c) {
  ver::eos::MixtureIsv isv = m.initial_isv();
  if (theta) isv.theta = *theta;
  if (chi) isv.chi = *chi;
  if (c) isv.c = *c;
  return isv;
}

EosRow eos_row(const ver::eos::MixturePoint& p, const ver::eos::MixtureIsv& isv) {
  return EosRow{p.rho,
                p.e,
                p.mix.p,
                p.mix.T,
                p.cs,
                p.gas.T,
                p.solid.T,
                p.gas.p,
                p.solid.p,
                p.phases.rho1,
                p.phases.rho2,
                isv.theta,
                static_cast<std::int32_t>(p.status)};
}

template <class Form>
py::array_t<EosRow> eos_on(const ver::Material& m,
                           py::array_t<double, py::array::c_style | py::array::forcecast> rho,
                           py::array_t<double, py::array::c_style | py::array::forcecast> x,
                           std::optional<double> theta, std::optional<double> chi,
                           std::optional<double> c, Form form) {
  if (rho.size() != x.size())
    throw std::invalid_argument("rho and the second array differ in size");
  const ver::eos::MixtureIsv isv = isv_of(m, theta, chi, c);
  py::array_t<EosRow> out(rho.size());
  auto o = out.mutable_unchecked<1>();
  const double* r = rho.data();
  const double* v = x.data();
  for (py::ssize_t i = 0; i < rho.size(); ++i) o(i) = eos_row(form(m.eos, r[i], v[i], isv), isv);
  return out;
}

py::array_t<HugoniotRow> hugoniot(const ver::Material& m, const std::string& kind, double pmin,
                                  double pmax, int points) {
  if (kind != "pte" && kind != "solid") throw std::invalid_argument("kind is 'pte' or 'solid'");
  if (!(pmin > 0.0 && pmax > pmin && points >= 2))
    throw std::invalid_argument("need 0 < pmin < pmax and points >= 2");
  const auto k = kind == "solid" ? ver::eos::HugoniotKind::kSolid : ver::eos::HugoniotKind::kPte;
  const auto start = ver::eos::origin(m.eos, k, m.input[ver::Key::RHO], m.dc.c_init);
  const auto curve = ver::eos::hugoniot(m.eos, start, pmin, pmax, points);
  py::array_t<HugoniotRow> out(static_cast<py::ssize_t>(curve.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const auto& h = curve[i];
    o(static_cast<py::ssize_t>(i)) = HugoniotRow{
        h.p, h.rho, h.Us, h.up, h.T, h.theta, h.e, h.rho2, static_cast<std::int32_t>(h.status)};
  }
  return out;
}

py::array_t<PointRow> uniaxial_strain(const ver::Material& m, double rate, double to_density,
                                      double tolerance) {
  ver::point::Path path;
  path.source = "python";
  ver::point::Segment s;
  s.kind = ver::point::PathKind::kUniaxialStrain;
  s.rate = rate;
  s.end = ver::point::EndKind::kDensity;
  s.end_value = to_density;
  const auto bad = ver::point::check_segment(s, "");
  if (!bad.empty()) throw std::invalid_argument(bad[0].message);
  path.segments.push_back(s);
  path.step.tolerance = tolerance;
  std::vector<PointRow> rows;
  const ver::point::RunResult r = ver::point::run_path(m, path, [&](const ver::point::Row& row) {
    const ver::point::PointState& st = *row.state;
    rows.push_back(PointRow{st.t * 1e-5, st.rho, st.e, st.eos.mix.p, ver::point::stress(st)[0],
                            st.isv.theta, st.eos.gas.T, st.eos.solid.T});
  });
  if (!r.ok) throw std::runtime_error(r.error);
  py::array_t<PointRow> out(static_cast<py::ssize_t>(rows.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < rows.size(); ++i) o(static_cast<py::ssize_t>(i)) = rows[i];
  return out;
}

py::array_t<double> to_array(const double* v, std::size_t n) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}

/// One constitutive update of a cell (ep_module/update.hpp) from the material's reference
/// state (rho0, e = 0, the initial extra variables).
py::dict update_cell(const ver::Material& m, const std::array<double, 6>& D_per_s, double dt_s,
                     double rho_new) {
  const ver::ModelLevels levels = m.options.levels;
  std::string error;
  const std::optional<ver::point::PointState> start = ver::point::initial_state(m, levels, error);
  if (!start) throw std::runtime_error(error);
  ver::CeIsv isv = start->isv;
  const double p_old = start->eos.mix.p;
  ver::CellInput in;
  for (int i = 0; i < 6; ++i) in.D[i] = D_per_s[i] * 1e-5;  // 1/s -> 1/(10 us)
  in.dt = dt_s / 1e-5;
  in.rho_new = rho_new;
  in.p_old = p_old;
  const ver::UpdateConstants k = ver::update_constants(m);
  const ver::CellResult r = ver::update_cell(k, levels, in, isv);
  py::dict out;
  out["status"] = static_cast<int>(r.status);
  out["message"] = std::string(ver::describe(r.status));
  out["s"] = to_array(r.s.data(), 6);
  out["usm"] = r.usm;
  out["entropy_production"] = r.entropy_production;
  out["e"] = to_array(isv.e.data(), 5);
  out["lambda"] = to_array(isv.lambda.data(), 5);
  out["c"] = isv.c;
  out["theta"] = isv.theta;
  out["chi"] = isv.chi;
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, mod) {
  PYBIND11_NUMPY_DTYPE(EosRow, rho, e, p, T, cs, T1, T2, p1, p2, rho1, rho2, theta, status);
  PYBIND11_NUMPY_DTYPE(HugoniotRow, p, rho, Us, up, T, theta, e, rho2, status);
  PYBIND11_NUMPY_DTYPE(PointRow, t, rho, e, p, sigma11, theta, T1, T2);
  mod.doc() = "The VER two-phase porous material model (C++ library ver_static / ver_point).";
  mod.attr("__version__") = std::string(ver::build_version());
  mod.attr("commit") = std::string(ver::build_commit());
  py::class_<ver::Material>(mod, "Material",
                            "A VP_data row with its derived constants (docs/vp_data.md).")
      .def(py::init(&load), py::arg("vp_data"), py::arg("name"),
           py::arg("values") = std::map<std::string, double>{},
           "Material(vp_data, name, values={}): row `name` of the VP_data file; `values` "
           "replaces keys of the row (e.g. {'PSI00': 300.0}) before the validation and the "
           "derived constants.")
      .def_property_readonly("name", [](const ver::Material& m) { return m.name; })
      .def("params", &params,
           "The row's 27 input values by key (model input units: cm, g, 10 us, K; "
           "docs/vp_data.md).");
  mod.def(
      "eos_energy",
      [](const ver::Material& m, py::array_t<double, py::array::c_style | py::array::forcecast> rho,
         py::array_t<double, py::array::c_style | py::array::forcecast> e,
         std::optional<double> theta, std::optional<double> chi, std::optional<double> c) {
        return eos_on(m, rho, e, theta, chi, c,
                      [](const auto& k, double r, double v, const auto& isv) {
                        return ver::eos::energy_form(k, r, v, isv);
                      });
      },
      py::arg("material"), py::arg("rho"), py::arg("e"), py::arg("theta") = py::none(),
      py::arg("chi") = py::none(), py::arg("c") = py::none(),
      "EOS in the energy form (eq. 6-8) on 1D arrays rho (g/cm3) and e (kJ/g) at fixed extra "
      "variables (default: the material's initial theta, chi = 0, c). Returns a structured "
      "array: rho g/cm3, e kJ/g, p GPa, T K (mixture), cs km/s, T1 T2 K (gas, solid), p1 p2 "
      "GPa, rho1 rho2 g/cm3, theta, status (0 ok).");
  mod.def(
      "eos_temperature",
      [](const ver::Material& m, py::array_t<double, py::array::c_style | py::array::forcecast> rho,
         py::array_t<double, py::array::c_style | py::array::forcecast> T,
         std::optional<double> theta, std::optional<double> chi, std::optional<double> c) {
        return eos_on(m, rho, T, theta, chi, c,
                      [](const auto& k, double r, double v, const auto& isv) {
                        return ver::eos::temperature_form(k, r, v, isv);
                      });
      },
      py::arg("material"), py::arg("rho"), py::arg("T"), py::arg("theta") = py::none(),
      py::arg("chi") = py::none(), py::arg("c") = py::none(),
      "EOS in the temperature form on 1D arrays rho (g/cm3) and T (K, the mixture (T1 + T2) / "
      "2); the fields of eos_energy.");
  mod.def("hugoniot", &hugoniot, py::arg("material"), py::arg("kind") = "pte",
          py::arg("pmin") = 0.01, py::arg("pmax") = 60.0, py::arg("points") = 200,
          "The PTE Hugoniot of the porous mixture (kind='pte') or of the solid ('solid') at "
          "log-spaced pressures: p GPa, rho g/cm3, Us up km/s, T K, theta, e kJ/g, rho2 g/cm3, "
          "status (0 ok).");
  mod.def("uniaxial_strain", &uniaxial_strain, py::arg("material"), py::arg("rate"),
          py::arg("to_density"), py::arg("tolerance") = 1e-4,
          "The material point under uniaxial strain at `rate` (1/s, > 0) to `to_density` "
          "(g/cm3), as `ver point` (docs/point.md): t s, rho g/cm3, e kJ/g, p GPa, sigma11 GPa "
          "(tension positive), theta, T1 T2 K. Raises RuntimeError when a step fails.");
  mod.def("update_cell", &update_cell, py::arg("material"), py::arg("D"), py::arg("dt"),
          py::arg("rho_new"),
          "One Lagrangian constitutive update of a cell (docs/update.md): velocity gradient D "
          "(6 values 11 22 33 12 23 31, 1/s), step dt (s), density at n+1 rho_new (g/cm3), from "
          "the material's reference state. Returns a dict: "
          "status (0 ok) and message, s (mixture stress deviator, 6 values, GPa), usm (GPa), "
          "entropy_production (kJ/(g K)), the extra variables e, lambda (5 values, cm3/g), c, "
          "theta, chi (kJ/(g K)) at n+1.");
}
