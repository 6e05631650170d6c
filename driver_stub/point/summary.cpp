#include "driver_stub/point/summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/units.hpp"

namespace ver::point {

namespace {

using Json = nlohmann::ordered_json;

double seconds(double t) {
  return units::convert(t, units::kTime, units::kModel, units::kSI);
}

/// A number, or null when it is not finite.
Json num(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

}  // namespace

std::string summary_json(const Summary& s) {
  const RunStats& st = s.run.stats;
  const PointState& f = s.run.final_state;
  const double sigma11 = f.s[0] - f.eos.mix.p;
  Json j;
  j["material"] = s.material;
  if (!s.version.empty())
    j["provenance"] = {
        {"version", s.version}, {"command_line", s.command_line}, {"vp_data", s.vp_data}};
  j["path"] = s.path;
  j["status"] = s.run.ok ? "ok" : "failed";
  j["error"] = s.run.error;
  j["steps"] = st.steps;
  j["rejected_substeps"] = {{"tolerance", st.rejected_error}, {"failure", st.rejected_failure}};
  if (st.global.passes > 0)
    j["global_error"] = {{"estimate", num(st.global.estimate)},
                         {"met", st.global.met},
                         {"pilot_passes", st.global.passes},
                         {"local_tolerance", st.global.local_tolerance}};
  j["dt_s"] = {{"min", num(seconds(st.dt_min))}, {"max", num(seconds(st.dt_max))}};
  j["max_iterations"] = {{"compaction", st.max_compaction_iterations},
                         {"heat", st.max_heat_iterations},
                         {"strength", st.max_strength_iterations},
                         {"energy", st.max_energy_iterations},
                         {"control", st.max_control_iterations}};
  j["entropy_production"] = {{"total_kJ_gK", num(f.entropy_produced)},
                             {"min_step_kJ_gK", num(st.min_entropy_production)},
                             {"negative_steps", st.negative_entropy_steps}};
  j["eos_unstable_steps"] = st.eos_unstable_steps;
  j["energy_balance"] = {{"delta_e_kJ_g", num(s.balance.delta_e())},
                         {"work_kJ_g", num(s.balance.work())},
                         {"gross_work_kJ_g", num(s.balance.gross_work())},
                         {"relative_error", num(s.balance.relative_error())}};
  j["final"] = {{"t_s", num(seconds(f.t))},    {"rho_g_cm3", num(f.rho)},
                {"theta", num(f.isv.theta)},   {"p_GPa", num(f.eos.mix.p)},
                {"sigma11_GPa", num(sigma11)}, {"T1_K", num(f.eos.gas.T)},
                {"T2_K", num(f.eos.solid.T)}};
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string summary_text(const Summary& s) {
  const RunStats& st = s.run.stats;
  const PointState& f = s.run.final_state;
  std::string o;
  o += fmt::format("ver point {} ({}): {}\n", s.material, s.path,
                   s.run.ok ? "ok" : "FAILED: " + s.run.error);
  o += fmt::format(
      "  steps {}, rejected sub-steps {} (tolerance) + {} (failure), dt {:.3g} .. {:.3g} s\n",
      st.steps, st.rejected_error, st.rejected_failure, seconds(st.dt_min), seconds(st.dt_max));
  if (st.global.passes > 0)
    o += fmt::format(
        "  global error estimate {:.3g} ({}), local tolerance {:.3g}, {} pilot pass(es)\n",
        st.global.estimate,
        st.global.met ? "within the global tolerance" : "NOT within the global tolerance",
        st.global.local_tolerance, st.global.passes);
  o += fmt::format("  max iterations: compaction {}, heat {}, strength {}, energy {}, control {}\n",
                   st.max_compaction_iterations, st.max_heat_iterations, st.max_strength_iterations,
                   st.max_energy_iterations, st.max_control_iterations);
  o += fmt::format("  entropy production {:.6g} kJ/(g K), smallest step {:.3g}, {} negative\n",
                   f.entropy_produced, st.min_entropy_production, st.negative_entropy_steps);
  o += fmt::format(
      "  energy balance: e - e0 = {:.12g} kJ/g, int sigma:D/rho dt = {:.12g} kJ/g, "
      "relative error {:.3g}\n",
      s.balance.delta_e(), s.balance.work(), s.balance.relative_error());
  o += fmt::format("  final: rho {:.6g} g/cm3, theta {:.6g}, p {:.6g} GPa, sigma11 {:.6g} GPa\n",
                   f.rho, f.isv.theta, f.eos.mix.p, f.s[0] - f.eos.mix.p);
  return o;
}

}  // namespace ver::point
