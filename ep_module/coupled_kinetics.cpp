#include "ep_module/coupled_kinetics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ver {
namespace {

/// The heat-exchange side of a trial theta: the forces at (theta, chi_n), r_n and beta.
struct AtTheta {
  bool valid = false;
  eos::Forces at_old_chi;
  double r_n = 0.0, beta = 0.0;
};

eos::ForceLine force_line(const Frame& f) {
  return {f.k.eos, f.rho, f.S, f.chi_old, f.c, eos::contract(f.a, f.a)};
}

AtTheta at_theta(const Frame& f, const eos::ForceLine& line, double theta) {
  AtTheta out;
  out.at_old_chi = line.at(theta);
  if (out.at_old_chi.status != eos::EosStatus::kOk) return out;
  out.r_n = out.at_old_chi.r;
  out.beta = 2.0 * ratio_slope(f) * f.dt * heat_transfer_coefficient(f.k.heat, theta) / f.rho;
  out.valid = std::isfinite(out.r_n);
  return out;
}

KineticResidual residual_at(const Frame& f, double theta0, double theta, const AtTheta& a,
                            double r) {
  KineticResidual out;
  const eos::MixtureConstants& k = f.k.eos;
  const double kappa = ratio_slope(f);
  out.r_n = a.r_n;
  out.chi = f.chi_old + (r - a.r_n) / kappa;
  out.forces = eos::shift_chi(k, a.at_old_chi, f.rho, f.c, out.chi - f.chi_old);
  if (out.forces.status != eos::EosStatus::kOk) return out;
  const eos::Forces& F = out.forces;

  // compaction (eq. 23): psi0 and its slope, zero at and below theta0
  const CompactionConstants& kc = f.k.compaction;
  const double psi = psi0(kc, theta, theta0);
  const double dpsi =
      theta > theta0 ? kc.psi00 * ((1.0 - 2.0 * theta) * (theta - theta0) + theta * (1.0 - theta))
                     : 0.0;
  // heat exchange (eq. 18): d beta/d theta through k_eff
  const HeatExchangeConstants& kh = f.k.heat;
  const double dbeta = -a.beta * (kh.k2 - kh.k1) / (kh.k2 * theta + kh.k1 * (1.0 - theta));
  // r_n(theta): T1 ~ rho1^(gamma1 - 1), T2 ~ rho2^gamma2 at fixed chi_n (eq. 6, 11, 14)
  const double drn = -(k.gas.gamma - 1.0) / theta - k.solid.gamma / (1.0 - theta);
  // Pi0 (eq. 8): its slopes in theta at fixed chi and in chi at fixed theta
  const double k1 = 0.5 / (f.c * k.gas.cv), k2 = 0.5 / ((1.0 - f.c) * k.solid.cv);
  const double dPi0_dtheta =
      (F.dPi0_dtheta_cold + (k.solid.gamma + 1.0) * F.dp2_dT2 * F.T2 / (1.0 - theta) +
       k.gas.gamma * F.p1 / theta) /
      f.rho;
  const double dPi0_dchi = -(F.dp2_dT2 * F.T2 * k2 + F.p1 * k1) / f.rho;
  const double e = std::exp(r), inv = 1.0 / e;
  const double sinh_r = 0.5 * (e - inv), cosh_r = 0.5 * (e + inv);

  out.F[0] = theta - f.theta_old + f.dt * F.Pi0 * psi;
  out.F[1] = r - a.r_n + a.beta * sinh_r;
  // chi(theta, r): dchi/dtheta = -drn/kappa, dchi/dr = 1/kappa
  out.J[0] = 1.0 + f.dt * ((dPi0_dtheta - dPi0_dchi * drn / kappa) * psi + F.Pi0 * dpsi);
  out.J[1] = f.dt * psi * dPi0_dchi / kappa;
  out.J[2] = -drn + dbeta * sinh_r;
  out.J[3] = 1.0 + a.beta * cosh_r;
  out.valid = std::isfinite(out.F[0]) && std::isfinite(out.F[1]) && std::isfinite(out.J[0]) &&
              std::isfinite(out.J[1]) && std::isfinite(out.J[2]) && std::isfinite(out.J[3]);
  return out;
}

/// One iterate: theta, r solved on F2 = 0 at that theta (no EOS evaluation: r_n and beta are
/// fixed by theta) from `r_guess`, and F, J there.
struct Iterate {
  KineticResidual x;
  double r = 0.0;
  int heat_iterations = 0;
};

Iterate iterate(const Frame& f, const eos::ForceLine& line, double theta0, double theta,
                double r_guess) {
  Iterate out;
  const AtTheta a = at_theta(f, line, theta);
  if (!a.valid) return out;
  const RatioSolve s = solve_temperature_ratio(a.r_n, a.beta, f.levels.solver.tolerance,
                                               f.levels.solver.max_iterations, r_guess);
  out.heat_iterations = s.iterations;
  if (!s.converged) return out;
  out.r = s.x;
  out.x = residual_at(f, theta0, theta, a, s.x);
  return out;
}

}  // namespace

KineticResidual kinetic_residual(const Frame& f, double theta0, double theta, double r) {
  const AtTheta a = at_theta(f, force_line(f), theta);
  if (!a.valid) return {};
  return residual_at(f, theta0, theta, a, r);
}

CoupledSolve coupled_kinetics(const Frame& f, double theta0) {
  CoupledSolve out;
  const double x_tol = f.levels.solver.tolerance * std::min(f.theta_old, 1.0 - f.theta_old);
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  auto done = [&](double theta, const Iterate& y) {
    out.theta = theta;
    out.chi = y.x.chi;
    out.forces = y.x.forces;
    out.converged = true;
    return out;
  };

  const eos::ForceLine line = force_line(f);
  double theta = f.theta_old;
  Iterate y = iterate(f, line, theta0, theta, 0.0);
  ++out.evaluations;
  out.heat_iterations += y.heat_iterations;
  if (!y.x.valid) return out;
  // The bracket, exact as in the nested solve: G(theta_n) > 0 puts the root in
  // (max(theta0, 0), theta_n), where G(theta0) = theta0 - theta_n < 0; G(theta_n) < 0 in
  // (theta_n, 1), where G(1) = 1 - theta_n > 0.
  const double g_old = y.x.F[0];
  if (g_old == 0.0) return done(theta, y);
  double lo = g_old > 0.0 ? std::max(theta0, 0.0) : theta;
  double hi = g_old > 0.0 ? theta : 1.0;
  double last_step = hi - lo;
  for (int it = 1; it <= f.levels.solver.max_iterations; ++it) {
    out.iterations = it;
    // Newton on the 2x2 system at F2 = 0: the theta step is -F1 over the Schur complement
    // J11 - J12 J21 / J22 (dG/dtheta along F2 = 0); the r step is the next r solve's start.
    const KineticResidual& x = y.x;
    const Eigen::Matrix2d J{{x.J[0], x.J[1]}, {x.J[2], x.J[3]}};
    const Eigen::Vector2d step = J.partialPivLu().solve(-Eigen::Vector2d{x.F[0], x.F[1]});
    if (!step.allFinite()) return out;
    // converged: the Newton step is below the nested solve's tolerance in theta
    if (std::abs(step[0]) <= std::max(x_tol, 4.0 * kEps * theta)) return done(theta, y);
    double next = theta + step[0];
    double r_guess = y.r + step[1];
    // safeguard: bisect when Newton leaves the bracket or does not halve the previous step
    if (!(next > lo && next < hi) || std::abs(step[0]) > 0.5 * last_step) {
      next = 0.5 * (lo + hi);
      r_guess = y.r;
      if (!(hi - lo > std::max(x_tol, 4.0 * kEps * theta))) return done(theta, y);
    }
    last_step = std::abs(next - theta);
    theta = next;
    y = iterate(f, line, theta0, theta, r_guess);
    ++out.evaluations;
    out.heat_iterations += y.heat_iterations;
    if (!y.x.valid) return out;
    if (y.x.F[0] == 0.0) return done(theta, y);
    (y.x.F[0] > 0.0 ? hi : lo) = theta;
  }
  return out;
}

}  // namespace ver
