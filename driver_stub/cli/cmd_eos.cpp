// ver eos: one evaluation of the mixture EOS in energy or temperature form, or the PTE state.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "driver_stub/cli/commands.hpp"
#include "driver_stub/cli/eos_report.hpp"
#include "driver_stub/cli/fit_range.hpp"
#include "eos_module/equilibrium.hpp"
#include "eos_module/mixture.hpp"

namespace ver::cli {

namespace {

struct EosOptions {
  std::string material;
  std::optional<double> energy;
  std::optional<double> temperature;
  double rho = 0.0;
  std::optional<double> theta;
  std::optional<double> chi;
  std::optional<double> mass_fraction;
  bool pte = false;
  bool json = false;
};

bool inside_unit_interval(double x) {
  return std::isfinite(x) && x > 0.0 && x < 1.0;
}

/// Checks that do not need the material; throws UsageError naming the option and the range.
void check_options(const EosOptions& o) {
  if (o.energy && o.temperature)
    throw UsageError(
        "--energy and --temperature cannot be given together: use either the energy form "
        "(--energy E, kJ/g) or the temperature form (--temperature T, K)");
  if (!o.energy && !o.temperature)
    throw UsageError(
        "one of --energy E (kJ/g, any finite value) or --temperature T (K, > 0) "
        "is required");
  if (!std::isfinite(o.rho) || o.rho <= 0.0)
    throw UsageError(
        fmt::format("--rho must be a positive, finite density in g/cm3 (got {})", echo(o.rho)));
  if (o.energy && !std::isfinite(*o.energy))
    throw UsageError(
        fmt::format("--energy must be a finite specific energy in kJ/g (got {})", echo(*o.energy)));
  if (o.temperature && (!std::isfinite(*o.temperature) || *o.temperature <= 0.0))
    throw UsageError(
        fmt::format("--temperature must be a positive, finite temperature in K (got {})",
                    echo(*o.temperature)));
  if (o.theta && !inside_unit_interval(*o.theta))
    throw UsageError(
        fmt::format("--theta must be a gas volume fraction in (0, 1) (got {})", echo(*o.theta)));
  if (o.chi && !std::isfinite(*o.chi))
    throw UsageError(fmt::format(
        "--chi must be a finite entropy disequilibrium in kJ/(g K) (got {})", echo(*o.chi)));
  if (o.mass_fraction && !inside_unit_interval(*o.mass_fraction))
    throw UsageError(fmt::format("--mass-fraction must be a gas mass fraction in (0, 1) (got {})",
                                 echo(*o.mass_fraction)));
  if (o.pte && !o.energy)
    throw UsageError(
        "--pte needs --energy E (kJ/g): the PTE state is found at given density "
        "and energy");
  if (o.pte && (o.theta || o.chi))
    throw UsageError("--theta and --chi cannot be used with --pte: the PTE state solves for them");
}

int run_eos(const GlobalOptions& global, const EosOptions& o) {
  check_options(o);
  const LoadedMaterial loaded = load(global, o.material);
  const Material& m = loaded.material;

  eos::MixtureIsv isv = m.initial_isv();
  if (o.mass_fraction) isv.c = *o.mass_fraction;
  if (o.theta) isv.theta = *o.theta;
  if (o.chi) isv.chi = *o.chi;

  EosReport report;
  report.material = m.name;
  if (o.pte) {
    const eos::EquilibriumPoint eq = eos::pte_state(m.eos, o.rho, *o.energy, isv.c);
    report.form = "pte";
    report.status = eq.status;
    report.iterations = eq.iterations;
    report.isv = eq.isv;
    report.point = eq.state;
  } else if (o.energy) {
    report.form = "energy";
    report.point = eos::energy_form(m.eos, o.rho, *o.energy, isv);
    report.status = report.point.status;
    report.iterations = report.point.iterations;
    report.isv = isv;
  } else {
    report.form = "temperature";
    report.point = eos::temperature_form(m.eos, o.rho, *o.temperature, isv);
    report.status = report.point.status;
    report.iterations = report.point.iterations;
    report.isv = isv;
  }
  report.rho_in = o.rho;
  report.given = o.energy ? *o.energy : *o.temperature;

  fmt::print("{}", o.json ? report_json(report) : report_text(report));
  if (report.status == eos::EosStatus::kOk) {
    RangeWarnings range("eos");
    range.check(report.point, m.eos.solid.rho0, "the state");
  }
  if (report.status != eos::EosStatus::kOk) {
    fmt::print(stderr, "ver eos: {}: {}\n", status_name(report.status), describe(report.status));
    if (o.energy && !o.pte) {
      // What energy this density and these extra variables take: the temperature form at 300 K.
      const eos::MixturePoint ref = eos::temperature_form(m.eos, o.rho, 300.0, isv);
      if (ref.status == eos::EosStatus::kOk)
        fmt::print(stderr,
                   "ver eos: hint: at rho = {} g/cm3 with these extra variables (theta = {}) the "
                   "energy at 300 K is e = {:.6g} kJ/g and lower energies approach the cold "
                   "curve; give a larger --energy, the temperature form (--temperature T), or "
                   "--pte (theta and chi solved)\n",
                   echo(o.rho), echo(isv.theta), ref.e);
    }
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_eos_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<EosOptions>();
  CLI::App* sub =
      app.add_subcommand("eos",
                         "Evaluate the mixture EOS at a density and an energy or a temperature "
                         "(model units: g/cm3, kJ/g = (km/s)^2, K, GPa)");
  sub->fallthrough();
  sub->add_option("material", o->material, "Material name in VP_data (case-insensitive)")
      ->required();
  sub->add_option("--energy,-e", o->energy,
                  "Specific internal energy E, kJ/g = (km/s)^2 (energy form; 0 = reference)");
  sub->add_option("--temperature,-T", o->temperature,
                  "Mixture temperature T = (T1 + T2)/2, K (temperature form)");
  sub->add_option("--rho,-r", o->rho, "Mixture density rho, g/cm3 (> 0)")->required();
  sub->add_option("--theta", o->theta,
                  "Gas volume fraction theta, 1, in (0, 1) (default: the material's initial "
                  "theta)");
  sub->add_option("--chi", o->chi, "Entropy disequilibrium chi, kJ/(g K) (default: 0)");
  sub->add_option("--mass-fraction", o->mass_fraction,
                  "Gas mass fraction c, 1, in (0, 1) (default: the material's initial c)");
  sub->add_flag("--pte", o->pte,
                "With --energy: solve for pressure-temperature equilibrium (theta and chi "
                "free) and print that state");
  sub->add_flag("--json", o->json, "Print the result as JSON instead of text");
  return {sub, [&global, o] { return run_eos(global, *o); }};
}

}  // namespace ver::cli
