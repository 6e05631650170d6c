#include "driver_stub/cli/eos_report.hpp"

#include <fmt/format.h>

#include <iterator>

#include "driver_stub/cli/common.hpp"
#include "driver_stub/cli/json.hpp"

namespace ver::cli {

namespace {

// Units of the reported quantities (model units).
constexpr std::string_view kDensityUnit = "g/cm3";
constexpr std::string_view kPressureUnit = "GPa";
constexpr std::string_view kEnergyUnit = "kJ/g";
constexpr std::string_view kEntropyUnit = "kJ/(g K)";
constexpr std::string_view kVelocityUnit = "km/s";
constexpr std::string_view kDpDrhoUnit = "GPa cm3/g";
constexpr std::string_view kDpDTUnit = "GPa/K";
constexpr std::string_view kDeDrhoUnit = "kJ cm3/g^2";

bool temperature_given(const EosReport& r) {
  return r.form == "temperature";
}

void line(std::string& out, std::string_view label, double value, std::string_view unit) {
  fmt::format_to(std::back_inserter(out), "  {:<14}{:>25}  {}\n", label, number(value), unit);
}

}  // namespace

std::string report_text(const EosReport& r) {
  const eos::MixturePoint& p = r.point;
  std::string out;
  auto put = std::back_inserter(out);
  fmt::format_to(put, "{}: {} form at rho = {} g/cm3, {} = {} {}\n", r.material, r.form,
                 echo(r.rho_in), temperature_given(r) ? "T" : "e", echo(r.given),
                 temperature_given(r) ? "K" : "kJ/g");
  if (r.status == eos::EosStatus::kOk) {
    fmt::format_to(put, "status: ok, {} iterations\n", r.iterations);
  } else {
    fmt::format_to(put, "status: {} ({}), {} iterations\n", status_name(r.status),
                   eos::describe(r.status), r.iterations);
  }
  out += "extra variables\n";
  line(out, "c", r.isv.c, "1");
  line(out, "theta", r.isv.theta, "1");
  line(out, "chi", r.isv.chi, kEntropyUnit);
  if (r.status != eos::EosStatus::kOk) return out;  // no state to show
  out += "mixture\n";
  line(out, "p", p.mix.p, kPressureUnit);
  line(out, "T", p.mix.T, "K");
  line(out, "e", p.e, kEnergyUnit);
  line(out, "S", p.S, kEntropyUnit);
  line(out, "cs", p.cs, kVelocityUnit);
  line(out, "(dp/drho)_T", p.mix.dp_drho_T, kDpDrhoUnit);
  line(out, "(dp/dT)_rho", p.mix.dp_dT_rho, kDpDTUnit);
  line(out, "(de/drho)_T", p.mix.de_drho_T, kDeDrhoUnit);
  line(out, "(de/dT)_rho", p.mix.de_dT_rho, kEntropyUnit);
  out += "gas (phase 1)\n";
  line(out, "rho1", p.phases.rho1, kDensityUnit);
  line(out, "p1", p.gas.p, kPressureUnit);
  line(out, "T1", p.gas.T, "K");
  line(out, "S1", p.phases.S1, kEntropyUnit);
  out += "solid (phase 2)\n";
  line(out, "rho2", p.phases.rho2, kDensityUnit);
  line(out, "p2", p.solid.p, kPressureUnit);
  line(out, "T2", p.solid.T, "K");
  line(out, "S2", p.phases.S2, kEntropyUnit);
  line(out, "G2", p.G2, kPressureUnit);
  out += "thermodynamic forces (eq. 8)\n";
  line(out, "Pi0", p.Pi0, kEnergyUnit);
  line(out, "Psi", p.Psi, "K");
  return out;
}

std::string report_json(const EosReport& r) {
  const eos::MixturePoint& p = r.point;
  JsonWriter json;
  json.string("material", r.material);
  json.string("form", r.form);
  json.string("status", status_name(r.status));
  json.string("status_description", eos::describe(r.status));
  json.integer("iterations", r.iterations);
  json.begin("input");
  json.quantity("rho", r.rho_in, kDensityUnit);
  if (temperature_given(r)) {
    json.quantity("T", r.given, "K");
  } else {
    json.quantity("e", r.given, kEnergyUnit);
  }
  json.end();
  json.begin("extra_variables");
  json.quantity("c", r.isv.c, "1");
  json.quantity("theta", r.isv.theta, "1");
  json.quantity("chi", r.isv.chi, kEntropyUnit);
  json.end();
  if (r.status != eos::EosStatus::kOk) return json.finish();  // no state to show
  json.begin("mixture");
  json.quantity("p", p.mix.p, kPressureUnit);
  json.quantity("T", p.mix.T, "K");
  json.quantity("e", p.e, kEnergyUnit);
  json.quantity("S", p.S, kEntropyUnit);
  json.quantity("cs", p.cs, kVelocityUnit);
  json.quantity("dp_drho_T", p.mix.dp_drho_T, kDpDrhoUnit);
  json.quantity("dp_dT_rho", p.mix.dp_dT_rho, kDpDTUnit);
  json.quantity("de_drho_T", p.mix.de_drho_T, kDeDrhoUnit);
  json.quantity("de_dT_rho", p.mix.de_dT_rho, kEntropyUnit);
  json.end();
  json.begin("gas");
  json.quantity("rho", p.phases.rho1, kDensityUnit);
  json.quantity("p", p.gas.p, kPressureUnit);
  json.quantity("T", p.gas.T, "K");
  json.quantity("S", p.phases.S1, kEntropyUnit);
  json.end();
  json.begin("solid");
  json.quantity("rho", p.phases.rho2, kDensityUnit);
  json.quantity("p", p.solid.p, kPressureUnit);
  json.quantity("T", p.solid.T, "K");
  json.quantity("S", p.phases.S2, kEntropyUnit);
  json.quantity("G", p.G2, kPressureUnit);
  json.end();
  json.quantity("Pi0", p.Pi0, kEnergyUnit);
  json.quantity("Psi", p.Psi, "K");
  return json.finish();
}

}  // namespace ver::cli
