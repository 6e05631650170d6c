#include "driver_stub/point/step.hpp"

#include <fmt/format.h>

#include <cmath>

#include "driver_stub/point/energy_update.hpp"

namespace ver::point {

namespace {

bool finite(const Sym6& a) {
  for (const double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

StepResult failure(StepResult r, StepStatus status, std::string message) {
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

Model make_model(const Material& m, const ModelLevels& levels, const SolveControl& solve) {
  Model model;
  model.k = update_constants(m);
  model.levels = levels;
  model.solve = solve;
  model.p_ambient = m.gc.p0;
  model.poisson = m.dc.poisson;
  return model;
}

std::string_view name(StepStatus status) {
  switch (status) {
    case StepStatus::kOk:
      return "ok";
    case StepStatus::kKernelFailed:
      return "kernel_failed";
    case StepStatus::kEosFailed:
      return "eos_failed";
    case StepStatus::kEnergyNoConvergence:
      return "energy_no_convergence";
    case StepStatus::kControlNoConvergence:
      return "control_no_convergence";
    case StepStatus::kOutOfRange:
      return "out_of_range";
  }
  return "unknown";
}

StepResult advance(const Model& model, const PointState& n, const Sym6& D, double dt) {
  StepResult r;
  r.dt = dt;
  const double trD = D[0] + D[1] + D[2];
  const double rho1 = n.rho * std::exp(-trD * dt);
  if (!std::isfinite(rho1) || !(rho1 > 0.0) || !finite(D))
    return failure(r, StepStatus::kOutOfRange,
                   fmt::format("density {} g/cm3 after the step is not usable", rho1));

  CeIsv isv = n.isv;
  const CellInput in{D, dt, rho1, n.eos.mix.p};
  r.cell = update_cell(model.k, model.levels, in, isv);
  if (r.cell.status != UpdateStatus::kOk)
    return failure(r, StepStatus::kKernelFailed,
                   fmt::format("update_cell: {} (rho {} -> {} g/cm3, dt = {} x 10 us)",
                               describe(r.cell.status), n.rho, rho1, dt));
  if (!finite(r.cell.s) || !(isv.theta > 0.0 && isv.theta < 1.0) || !std::isfinite(isv.chi))
    return failure(r, StepStatus::kOutOfRange,
                   fmt::format("update_cell returned theta = {}, chi = {}, s11 = {}", isv.theta,
                               isv.chi, r.cell.s[0]));

  const eos::MixtureIsv mix = mixture_isv(isv);
  const double a = n.e + 0.5 * dt * (contract(stress(n), D) / n.rho + contract(r.cell.s, D) / rho1);
  const double b = 0.5 * dt * trD / rho1;
  const EnergySolve es =
      solve_energy(model.k.eos, rho1, mix, a, b, a - b * n.eos.mix.p, model.solve.energy_tolerance,
                   model.solve.energy_max_iterations, model.levels.solver);
  r.energy_iterations = es.iterations;
  if (!usable(es.point.status))
    return failure(r, StepStatus::kEosFailed,
                   fmt::format("energy form at rho = {} g/cm3, e = {} (km/s)^2: {}", rho1, es.e,
                               eos::describe(es.point.status)));
  if (!es.converged)
    return failure(r, StepStatus::kEnergyNoConvergence,
                   fmt::format("energy fixed point not converged to {} in {} evaluations",
                               model.solve.energy_tolerance, es.iterations));

  PointState& s = r.next;
  s.t = n.t + dt;
  s.rho = rho1;
  s.e = es.e;
  s.eos = es.point;
  s.isv = isv;
  s.isv.rho_old = rho1;  // the post-EOS store
  s.isv.S_old = es.point.S;
  s.s = r.cell.s;
  s.D = D;
  for (int i = 0; i < 3; ++i) s.strain[i] = n.strain[i] + D[i] * dt;
  s.entropy_produced = n.entropy_produced + r.cell.entropy_production;
  s.modulus = r.cell.usm > 0.0 && std::isfinite(r.cell.usm) ? r.cell.usm : n.modulus;
  r.eos_unstable = es.point.status == eos::EosStatus::kImaginarySoundSpeed;
  if (!std::isfinite(s.e) || !std::isfinite(s.eos.mix.p) || !std::isfinite(s.eos.S))
    return failure(r, StepStatus::kOutOfRange, "non-finite energy, pressure or entropy");
  return r;
}

}  // namespace ver::point
