// ver hugoniot: a shock Hugoniot of the porous mixture (PTE) or of the solid, as CSV.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "driver_stub/cli/commands.hpp"
#include "driver_stub/cli/fit_range.hpp"
#include "eos_module/hugoniot.hpp"

namespace ver::cli {

namespace {

inline constexpr int kMaxPoints = 100000;

struct HugoniotOptions {
  std::string material;
  std::string kind;
  double pmin = 0.01;  // GPa
  double pmax = 60.0;  // GPa
  int points = 200;
};

void check_options(const HugoniotOptions& o) {
  if (!std::isfinite(o.pmin) || o.pmin <= 0.0)
    throw UsageError(
        fmt::format("--pmin must be a positive, finite pressure in GPa (got {})", echo(o.pmin)));
  if (!std::isfinite(o.pmax) || o.pmax <= o.pmin)
    throw UsageError(fmt::format(
        "--pmax must be a finite pressure in GPa above --pmin (got --pmin {}, --pmax {}); "
        "allowed: 0 < pmin < pmax",
        echo(o.pmin), echo(o.pmax)));
  if (o.points < 2 || o.points > kMaxPoints)
    throw UsageError(
        fmt::format("--points must be an integer in [2, {}] (got {})", kMaxPoints, o.points));
}

int run_hugoniot(const GlobalOptions& global, const HugoniotOptions& o) {
  check_options(o);
  const LoadedMaterial loaded = load(global, o.material);
  const Material& m = loaded.material;
  const eos::HugoniotKind kind =
      o.kind == "solid" ? eos::HugoniotKind::kSolid : eos::HugoniotKind::kPte;
  const eos::HugoniotOrigin start = eos::origin(m.eos, kind, m.input[Key::RHO], m.dc.c_init);
  const std::vector<eos::HugoniotPoint> curve =
      eos::hugoniot(m.eos, start, o.pmin, o.pmax, o.points);

  std::string out = "# p_GPa,rho_g_cm3,Us_km_s,up_km_s,T_K,theta,e_kJ_g,status\n";
  int failed = 0;
  RangeWarnings range("hugoniot");
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const eos::HugoniotPoint& h = curve[i];
    if (h.status != eos::EosStatus::kOk) ++failed;
    if (h.status == eos::EosStatus::kOk)
      range.check(h.p, h.T, h.T, h.rho2, m.eos.solid.rho0,
                  fmt::format("point {} (p = {:.6g} GPa)", i + 1, h.p));
    out +=
        fmt::format("{},{},{},{},{},{},{},{}\n", number(h.p), number(h.rho), number(h.Us),
                    number(h.up), number(h.T), number(h.theta), number(h.e), status_name(h.status));
  }
  fmt::print("{}", out);
  if (failed > 0) {
    fmt::print(stderr, "ver hugoniot: {} of {} points failed (see the status column)\n", failed,
               curve.size());
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_hugoniot_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<HugoniotOptions>();
  CLI::App* sub = app.add_subcommand(
      "hugoniot",
      "Print a shock Hugoniot from the Rankine-Hugoniot conditions as CSV, one row per "
      "log-spaced pressure (exit code 3 if any point failed)");
  sub->fallthrough();
  sub->add_option("material", o->material, "Material name in VP_data (case-insensitive)")
      ->required();
  sub->add_option("--kind", o->kind,
                  "pte: porous mixture in pressure-temperature equilibrium from (RHO, initial "
                  "c); solid: the solid phase alone from RHOS")
      ->required()
      ->check(CLI::IsMember({"pte", "solid"}, CLI::ignore_case));
  sub->add_option("--pmin", o->pmin, "Lowest shock pressure, GPa (> 0)")->capture_default_str();
  sub->add_option("--pmax", o->pmax, "Highest shock pressure, GPa (> pmin)")->capture_default_str();
  sub->add_option("--points", o->points,
                  fmt::format("Number of log-spaced pressures, in [2, {}]", kMaxPoints))
      ->capture_default_str();
  return {sub, [&global, o] { return run_hugoniot(global, *o); }};
}

}  // namespace ver::cli
