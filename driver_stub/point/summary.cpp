#include "driver_stub/point/summary.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/json_text.hpp"
#include "common/units.hpp"

namespace ver::point {

namespace {

std::string quote(std::string_view text) {
  return json_quote(text);
}

std::string num(double v) {
  return json_number(v);
}

double seconds(double t) {
  return units::convert(t, units::kTime, units::kModel, units::kSI);
}

}  // namespace

std::string summary_json(const Summary& s) {
  const RunStats& st = s.run.stats;
  const PointState& f = s.run.final_state;
  const double sigma11 = f.s[0] - f.eos.mix.p;
  std::string o = "{\n";
  o += fmt::format("  \"material\": {},\n  \"path\": {},\n", quote(s.material), quote(s.path));
  o += fmt::format("  \"status\": {},\n  \"error\": {},\n", quote(s.run.ok ? "ok" : "failed"),
                   quote(s.run.error));
  o += fmt::format("  \"steps\": {},\n", st.steps);
  o += fmt::format("  \"rejected_substeps\": {{\"tolerance\": {}, \"failure\": {}}},\n",
                   st.rejected_error, st.rejected_failure);
  o += fmt::format("  \"dt_s\": {{\"min\": {}, \"max\": {}}},\n", num(seconds(st.dt_min)),
                   num(seconds(st.dt_max)));
  o += fmt::format(
      "  \"max_iterations\": {{\"compaction\": {}, \"heat\": {}, \"strength\": {}, \"energy\": {}, "
      "\"control\": {}}},\n",
      st.max_compaction_iterations, st.max_heat_iterations, st.max_strength_iterations,
      st.max_energy_iterations, st.max_control_iterations);
  o += fmt::format(
      "  \"entropy_production\": {{\"total_kJ_gK\": {}, \"min_step_kJ_gK\": {}, "
      "\"negative_steps\": {}}},\n",
      num(f.entropy_produced), num(st.min_entropy_production), st.negative_entropy_steps);
  o += fmt::format("  \"eos_unstable_steps\": {},\n", st.eos_unstable_steps);
  o += fmt::format(
      "  \"energy_balance\": {{\"delta_e_kJ_g\": {}, \"work_kJ_g\": {}, \"gross_work_kJ_g\": {}, "
      "\"relative_error\": {}}},\n",
      num(s.balance.delta_e()), num(s.balance.work()), num(s.balance.gross_work()),
      num(s.balance.relative_error()));
  o += fmt::format(
      "  \"final\": {{\"t_s\": {}, \"rho_g_cm3\": {}, \"theta\": {}, \"p_GPa\": {}, "
      "\"sigma11_GPa\": {}, \"T1_K\": {}, \"T2_K\": {}}}\n",
      num(seconds(f.t)), num(f.rho), num(f.isv.theta), num(f.eos.mix.p), num(sigma11),
      num(f.eos.gas.T), num(f.eos.solid.T));
  o += "}\n";
  return o;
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
