// ver params: the 27 inputs, global and derived constants of a material as JSON.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "common/units.hpp"
#include "driver_stub/cli/commands.hpp"
#include "driver_stub/cli/json.hpp"

namespace ver::cli {

namespace {

struct ParamsOptions {
  std::string material;
  std::string fit;  // "" = the row's YFIT
};

constexpr double per_second(double model_rate) {
  return units::convert(model_rate, units::kStrainRate, units::kModel, units::kSI);
}

constexpr double seconds(double model_time) {
  return units::convert(model_time, units::kTime, units::kModel, units::kSI);
}

void write_fit(JsonWriter& json, std::string_view name, const RelaxationFit& fit) {
  json.begin(name);
  json.quantity("tau0", seconds(fit.tau0), "s");
  json.quantity("D0", fit.D0, "GPa");
  json.end();
}

void write_levels(JsonWriter& json, const ModelLevels& l) {
  static constexpr const char* kHeat[] = {"kinetic", "adiabatic", "equilibrium"};
  static constexpr const char* kCompaction[] = {"kinetic", "equilibrium"};
  json.begin("model_levels");
  json.string("strength", l.strength ? "on" : "off");
  json.string("heat_exchange", kHeat[static_cast<int>(l.heat)]);
  json.string("compaction", kCompaction[static_cast<int>(l.compaction)]);
  json.number("newton_tolerance", l.solver.tolerance);
  json.integer("newton_max_iterations", l.solver.max_iterations);
  json.string("kinetics_entropy", l.frame_entropy ? "end state (FRAME = 1)" : "S_n (FRAME = 0)");
  json.end();
}

int run_params(const GlobalOptions& global, const ParamsOptions& options) {
  std::optional<YieldFitForm> form;
  if (!options.fit.empty())
    form = options.fit == "consistent" ? YieldFitForm::kSelfConsistent : YieldFitForm::kAsPrinted;
  const LoadedMaterial loaded = load(global, options.material, form);
  const Material& m = loaded.material;

  JsonWriter json;
  json.string("material", m.name);
  json.string("file", loaded.file.string());
  json.begin("inputs");
  for (const KeyInfo& k : kKeys) {
    json.begin(k.name);
    json.number("value", m.input[k.key]);
    json.string("unit", k.unit);
    json.string("meaning", k.meaning);
    json.end();
  }
  json.end();
  json.begin("global_constants");
  json.quantity("p0", m.gc.p0, "GPa");
  json.quantity("T0", m.gc.T0, "K");
  json.end();
  json.begin("derived_constants");
  json.quantity("rho0g", m.dc.rho0g, "g/cm3");
  json.quantity("cvg", m.dc.cvg, "(km/s)^2/K");
  json.quantity("c_init", m.dc.c_init, "1");
  json.quantity("theta_init", m.dc.theta_init, "1");
  json.quantity("K", m.dc.K, "GPa");
  json.quantity("G", m.dc.G, "GPa");
  json.quantity("poisson", m.dc.poisson, "1");
  json.quantity("edot1", per_second(m.dc.edot1), "1/s");
  json.quantity("edot2", per_second(m.dc.edot2), "1/s");
  write_fit(json, "compression", m.dc.compression);
  write_fit(json, "tension", m.dc.tension);
  json.string("fit_form",
              m.dc.fit_form == YieldFitForm::kSelfConsistent ? "consistent" : "printed");
  json.end();
  write_levels(json, m.options.levels);
  fmt::print("{}", json.finish());
  return kExitOk;
}

}  // namespace

Command add_params_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<ParamsOptions>();
  CLI::App* sub = app.add_subcommand(
      "params", "Print a material's 27 VP_data inputs, global and derived constants as JSON");
  sub->fallthrough();
  sub->add_option("material", options->material, "Material name in VP_data (case-insensitive)")
      ->required();
  sub->add_option("--fit", options->fit,
                  "Form of the eq. 17 relaxation-time fit: printed (as in the report) or "
                  "consistent (eps = s/2G); default: the row's YFIT (printed)")
      ->check(CLI::IsMember({"printed", "consistent"}, CLI::ignore_case));
  return {sub, [&global, options] { return run_params(global, *options); }};
}

}  // namespace ver::cli
