// ver point: a homogeneous material point driven along a path (docs/point.md), as CSV.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "driver_stub/cli/commands.hpp"
#include "driver_stub/cli/fit_range.hpp"
#include "driver_stub/point/csv.hpp"
#include "driver_stub/point/integrator.hpp"
#include "driver_stub/point/path_file.hpp"
#include "driver_stub/point/path_settings.hpp"
#include "driver_stub/point/summary.hpp"
#include "driver_stub/version.hpp"

namespace ver::cli {

namespace {

struct PointOptions {
  std::string material;
  std::string path_file;
  bool uniaxial_strain = false, uniaxial_stress = false, hydrostatic = false,
       constant_pressure = false;
  std::optional<double> rate, to_density, to_strain, duration, pressure, ramp;
  // overrides of the path's settings
  std::optional<double> tolerance, global_tolerance, max_strain_step, dt;
  std::optional<int> min_steps;
  std::optional<long> max_steps;
  std::string control, strength, heat, compaction;
  std::string output;
  std::string summary;
  bool quiet = false;
};

/// The option that sets a segment key, for messages.
std::string option_of(std::string_view key) {
  if (key == "density") return "--to-density";
  if (key == "strain") return "--to-strain";
  return fmt::format("--{}", key);
}

bool has_segment_options(const PointOptions& o) {
  return o.rate || o.to_density || o.to_strain || o.duration || o.pressure || o.ramp;
}

point::Segment segment_from(const PointOptions& o) {
  const int kinds = int{o.uniaxial_strain} + int{o.uniaxial_stress} + int{o.hydrostatic} +
                    int{o.constant_pressure};
  if (kinds != 1)
    throw UsageError(
        "give --path FILE, or exactly one of --uniaxial-strain, --uniaxial-stress, "
        "--hydrostatic, --constant-pressure");
  point::Segment s;
  s.kind = o.uniaxial_strain   ? point::PathKind::kUniaxialStrain
           : o.uniaxial_stress ? point::PathKind::kUniaxialStress
           : o.hydrostatic     ? point::PathKind::kHydrostatic
                               : point::PathKind::kConstantPressure;
  const int ends =
      int{o.to_density.has_value()} + int{o.to_strain.has_value()} + int{o.duration.has_value()};
  if (ends != 1)
    throw UsageError(s.kind == point::PathKind::kConstantPressure
                         ? "--constant-pressure needs --duration T (s)"
                         : "give exactly one end: --to-density RHO (g/cm3), --to-strain EPS "
                           "(axial log strain) or --duration T (s)");
  if (o.to_density) {
    s.end = point::EndKind::kDensity;
    s.end_value = *o.to_density;
  } else if (o.to_strain) {
    s.end = point::EndKind::kStrain;
    s.end_value = *o.to_strain;
  } else {
    s.end = point::EndKind::kDuration;
    s.end_value = *o.duration;
  }
  if (s.kind == point::PathKind::kConstantPressure) {
    if (o.rate)
      throw UsageError("--rate cannot be used with --constant-pressure (the rate is solved)");
    if (!o.pressure) throw UsageError("--constant-pressure needs --pressure P (GPa, > 0)");
    s.pressure = *o.pressure;
    s.ramp = o.ramp.value_or(0.0);
  } else {
    if (o.pressure || o.ramp)
      throw UsageError("--pressure and --ramp belong to --constant-pressure");
    if (!o.rate) throw UsageError(fmt::format("--{} needs --rate R (1/s)", point::name(s.kind)));
    s.rate = *o.rate;
  }
  std::vector<Diagnostic> bad = point::check_segment(s, "");
  if (!bad.empty()) throw UsageError(fmt::format("{}: {}", option_of(bad[0].key), bad[0].message));
  return s;
}

/// Applies a setting override given on the command line (same ranges as in a path file).
void override_setting(point::Path& path, std::string_view key, const std::string& value) {
  const point::SettingResult r = point::apply_setting(path, key, value);
  if (r.outcome != point::SettingOutcome::kApplied)
    throw UsageError(fmt::format("{}: {}", option_of(key), r.message));
}

point::Path build_path(const PointOptions& o) {
  point::Path path;
  if (!o.path_file.empty()) {
    if (o.uniaxial_strain || o.uniaxial_stress || o.hydrostatic || o.constant_pressure ||
        has_segment_options(o))
      throw UsageError(
          "--path cannot be combined with the one-segment options (--uniaxial-strain ... "
          "--rate, --to-density, --to-strain, --duration, --pressure, --ramp)");
    point::PathFileResult r = point::read_path_file(o.path_file);
    if (!r.path) throw InputError(format_all(r.errors));
    path = std::move(*r.path);
  } else {
    path.source = "options";
    path.segments.push_back(segment_from(o));
  }
  const auto text = [](double v) { return fmt::format("{}", v); };
  if (o.tolerance) override_setting(path, "tolerance", text(*o.tolerance));
  if (o.global_tolerance) override_setting(path, "global_tolerance", text(*o.global_tolerance));
  if (o.max_strain_step) override_setting(path, "max_strain_step", text(*o.max_strain_step));
  if (o.dt) override_setting(path, "dt", text(*o.dt));
  if (o.min_steps) override_setting(path, "min_steps", std::to_string(*o.min_steps));
  if (o.max_steps) override_setting(path, "max_steps", std::to_string(*o.max_steps));
  if (!o.control.empty()) override_setting(path, "control", o.control);
  if (!o.strength.empty()) override_setting(path, "strength", o.strength);
  if (!o.heat.empty()) override_setting(path, "heat", o.heat);
  if (!o.compaction.empty()) override_setting(path, "compaction", o.compaction);
  return path;
}

int run_point(const GlobalOptions& global, const PointOptions& o) {
  const point::Path path = build_path(o);
  const LoadedMaterial loaded = load(global, o.material);

  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output);
    if (!file) throw OutputError(fmt::format("ver point: --output: cannot write '{}'", o.output));
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  point::CsvWriter csv(out);
  point::Summary summary;
  summary.material = loaded.material.name;
  summary.version = fmt::format("{} (commit {})", build_version(), build_commit());
  summary.command_line = global.command_line;
  summary.vp_data = loaded.file.string();
  summary.path = path.source;
  RangeWarnings range("point");
  const point::RowSink sink = [&](const point::Row& row) {
    csv(row);
    range.check(row.state->eos, loaded.material.eos.solid.rho0,
                fmt::format("row {} (t = {:.6g} s)", row.index, row.state->t * 1e-5));
    summary.balance.add(point::balance_row(row));
  };
  summary.run = point::run_path(loaded.material, path, sink);
  out.flush();

  if (!o.summary.empty()) {
    std::ofstream json(o.summary);
    if (!json) throw OutputError(fmt::format("ver point: --summary: cannot write '{}'", o.summary));
    json << point::summary_json(summary);
  }
  if (!o.quiet || !summary.run.ok) fmt::print(stderr, "{}", point::summary_text(summary));
  return summary.run.ok ? kExitOk : kExitFailed;
}

}  // namespace

Command add_point_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<PointOptions>();
  CLI::App* sub = app.add_subcommand(
      "point",
      "Drive a homogeneous material point along a path (a path file, or one segment from the "
      "options) and print its states as CSV; a summary goes to stderr (exit code 3 if the run "
      "failed). Time in s, rates in 1/s, density g/cm3, pressure GPa; see docs/point.md");
  sub->fallthrough();
  sub->add_option("material", o->material, "Material name in VP_data (case-insensitive)")
      ->required();
  sub->add_option("--path", o->path_file, "Path file (format: docs/point.md)");
  sub->add_flag("--uniaxial-strain", o->uniaxial_strain, "One segment: D = diag(d, 0, 0)");
  sub->add_flag("--uniaxial-stress", o->uniaxial_stress,
                "One segment: D = diag(d, x, x), x solved for sigma22 = sigma33 = 0");
  sub->add_flag("--hydrostatic", o->hydrostatic, "One segment: D = diag(d, d, d)");
  sub->add_flag("--constant-pressure", o->constant_pressure,
                "One segment: D = diag(x, x, x), x solved for p = --pressure");
  sub->add_option("--rate", o->rate,
                  "Axial strain rate, 1/s: a magnitude with --to-density / --to-strain (the end "
                  "sets the direction); signed with --duration (< 0 compresses)");
  sub->add_option("--to-density", o->to_density, "End at this density, g/cm3");
  sub->add_option("--to-strain", o->to_strain,
                  "End at this axial log strain eps11 = int D11 dt (< 0 compression)");
  sub->add_option("--duration", o->duration, "End after this time, s");
  sub->add_option("--pressure", o->pressure, "Constant pressure: the target p, GPa (> 0)");
  sub->add_option("--ramp", o->ramp,
                  "Constant pressure: reach the target linearly over this time, s (default 0: a "
                  "jump)");
  sub->add_option("--tolerance", o->tolerance,
                  "Sub-step tolerance: relative agreement of one full and two half steps "
                  "(default 1e-4; tightened by the global error control)");
  sub->add_option("--global-tolerance", o->global_tolerance,
                  "Bound on the estimated global relative error of sigma11 and theta at the "
                  "segment ends (default 1e-3; 0 switches the control off)");
  sub->add_option("--control", o->control, "What the tolerance is checked on: sigma11, theta, both")
      ->check(CLI::IsMember({"sigma11", "theta", "both"}));
  sub->add_option("--max-strain-step", o->max_strain_step,
                  "Largest |D| dt of a sub-step (default 1e-3)");
  sub->add_option("--min-steps", o->min_steps, "Fewest sub-steps per segment (default 50)");
  sub->add_option("--dt", o->dt, "Fixed sub-steps of this size, s (no error control)");
  sub->add_option("--max-steps", o->max_steps, "Cap of accepted steps (default 1e7)");
  sub->add_option("--strength", o->strength, "Strength of the solid: on, off (default: VP_data)")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_option("--heat", o->heat,
                  "Heat exchange: kinetic, adiabatic, equilibrium (default: VP_data)")
      ->check(CLI::IsMember({"kinetic", "adiabatic", "equilibrium"}));
  sub->add_option("--compaction", o->compaction,
                  "Compaction: kinetic, equilibrium (default: VP_data)")
      ->check(CLI::IsMember({"kinetic", "equilibrium"}));
  sub->add_option("--output,-o", o->output, "Write the CSV to this file instead of stdout");
  sub->add_option("--summary", o->summary, "Write the summary as JSON to this file");
  sub->add_flag("--quiet,-q", o->quiet, "No text summary on stderr unless the run fails");
  return {sub, [&global, o] { return run_point(global, *o); }};
}

}  // namespace ver::cli
