// ver shock RUN_DIR: the behind-shock state of a run's target material from its profiles
// (driver_stub/hydro/output/shock_state.hpp, docs/performance.md section 1), as JSON: p, the normal
// stress pxx = p - s_xx, rho, up, Us with their uncertainties and the Rankine-Hugoniot density
// and normal stress from Us and up.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "driver_stub/cli/commands.hpp"
#include "driver_stub/cli/json.hpp"
#include "driver_stub/hydro/output/run_folder.hpp"
#include "driver_stub/hydro/output/shock_state.hpp"

namespace ver::cli {

namespace {

struct ShockCliOptions {
  std::string run_dir;
  std::string material;
  double p_floor_gpa = 1e-3;
};

void uncertain(JsonWriter& j, std::string_view key, const hydro::Uncertain& v, double scale,
               std::string_view unit) {
  j.begin(key);
  j.number("value", v.value * scale);
  j.number("uncertainty", v.err * scale);
  j.string("unit", unit);
  j.end();
}

/// What to change in the run when no shock state was found (from the reason's wording).
std::string hint(const std::string& reason) {
  const auto has = [&](const char* words) { return reason.find(words) != std::string::npos; };
  if (has("fewer than 8 cells") || has("thinner than 4 cells") || has("no pure cell"))
    return "refine the mesh (ver run --cells with about twice the cells) so that the shocked "
           "layer spans more cells";
  if (has("not shocked")) return "lower --p-floor, or run longer (a later tstop)";
  if (has("no pressure front")) return "run longer (a later tstop) so that the shock enters";
  if (has("reached the end"))
    return "end the run earlier (tstop) or write profiles more often (control edit = ...) so "
           "that a profile sees the front inside the material";
  if (has("needs two") || has("same time"))
    return "write profiles more often (control edit = a smaller interval)";
  if (has("absent")) return "name the target material with --material";
  return "";
}

int run_shock(const ShockCliOptions& o) {
  std::string material = o.material;
  std::vector<hydro::MaterialProfile> profiles;
  try {
    hydro::checked_profiles(o.run_dir);
    profiles = hydro::read_profiles(o.run_dir, material);
  } catch (const hydro::RunFolderError& e) {
    throw InputError(fmt::format("ver shock: {}", e.what()));
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("ver shock: {}", e.what()));
  }
  const hydro::ShockState s = hydro::shock_state(profiles, o.p_floor_gpa * 1e10);
  JsonWriter j;
  j.string("run", o.run_dir);
  j.string("material", material);
  j.integer("profiles_read", static_cast<long long>(profiles.size()));
  j.string("status", s.ok ? "ok" : "no shock state: " + s.reason);
  if (!s.ok && !hint(s.reason).empty()) j.string("hint", hint(s.reason));
  if (s.ok) {
    const hydro::ShockedLayer& l = s.layer;
    j.number("t_s", s.t);
    j.integer("profiles_for_us", s.profiles);
    j.quantity("rho0", s.rho0, "g/cm3");
    uncertain(j, "p", s.p, 1e-10, "GPa");
    uncertain(j, "pxx", s.pxx, 1e-10, "GPa");
    uncertain(j, "rho", s.rho, 1.0, "g/cm3");
    uncertain(j, "up", s.up, 1e-5, "km/s");
    uncertain(j, "us", s.us, 1e-5, "km/s");
    uncertain(j, "rho_rankine_hugoniot", s.rho_rh, 1.0, "g/cm3");
    uncertain(j, "pxx_rankine_hugoniot", s.pxx_rh, 1e-10, "GPa");
    j.begin("layer");
    j.number("interface_cm", l.x_interface);
    j.number("front_cm", l.x_front);
    j.number("front_width_cm", l.front_width);
    j.number("cell_cm", l.cell);
    j.number("mass_g_per_cm2", l.mass);
    j.number("rho_peak", l.rho_peak);
    j.integer("core_cells", l.core_cells);
    j.end();
  }
  fmt::print("{}", j.finish());
  if (!s.ok)
    fmt::print(stderr, "ver shock: no shock state: {}{}\n", s.reason,
               hint(s.reason).empty() ? "" : "; " + hint(s.reason));
  return s.ok ? kExitOk : kExitFailed;
}

}  // namespace

Command add_shock_command(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<ShockCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "shock",
      "the behind-shock state (p, rho, up, Us with uncertainties) of a `ver run` directory's "
      "target material, as JSON (docs/performance.md)");
  sub->fallthrough();  // --vp-data after the subcommand too (accepted, not needed)
  sub->add_option("run_dir", options->run_dir, "a `ver run --out` directory")->required();
  sub->add_option("--material", options->material,
                  "the target material's name (default: the VER material)");
  sub->add_option("--p-floor", options->p_floor_gpa,
                  "GPa: a layer whose peak exceeds the pressure ahead by less is not shocked "
                  "(default 0.001)")
      ->check(CLI::PositiveNumber);
  return Command{sub, [options] { return run_shock(*options); }};
}

}  // namespace ver::cli
