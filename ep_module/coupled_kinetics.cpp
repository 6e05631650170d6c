#include "ep_module/coupled_kinetics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ep_module/compaction.hpp"
#include "ep_module/heat_exchange.hpp"

namespace ver {
namespace {

// The scalar r solve at theta_n stops at this step: the point then tells the sign of G (sign_of_g)
// and the 2x2 Newton steps take r the rest of the way.
constexpr double kStartTolerance = 1e-3;

/// The frame's constants of the residual, computed once per solve.
struct Coefficients {
  double k1 = 0.0;         // d ln T1/d chi = 1/(2 c cvg) (eq. 6, 14)
  double k2 = 0.0;         // -d ln T2/d chi = 1/(2 (1-c) cvs) (eq. 6, 11)
  double kappa = 0.0;      // dr/dchi = k1 + k2
  double inv_kappa = 0.0;  // 1/kappa
};

Coefficients coefficients(const Frame& f) {
  Coefficients c;
  c.k1 = 0.5 / (f.c * f.k.eos.gas.cv);
  c.k2 = 0.5 / ((1.0 - f.c) * f.k.eos.solid.cv);
  c.kappa = ratio_slope(f);
  c.inv_kappa = 1.0 / c.kappa;
  return c;
}

/// Everything of a trial theta that does not move with r: the forces at (theta, chi_n), r_n and
/// beta with their slopes in theta, psi0 and its slope.
struct AtTheta {
  bool valid = false;
  eos::Forces at_old_chi;
  double r_n = 0.0, drn = 0.0;              // ln(T1/T2) at (theta, chi_n) and d/dtheta
  double beta = 0.0, dbeta = 0.0;           // 2 kappa dt h(theta)/rho and d/dtheta
  double psi = 0.0, dpsi = 0.0;             // psi0(theta) and d/dtheta
  double inv_theta = 0.0, inv_solid = 0.0;  // 1/theta, 1/(1 - theta)
};

eos::ForceLine force_line(const Frame& f) {
  return {f.k.eos, f.rho, f.S, f.chi_old, f.c, eos::contract(f.a, f.a)};
}

AtTheta at_theta(const Frame& f, const Coefficients& c, const eos::ForceLine& line, double theta0,
                 double theta) {
  AtTheta out;
  out.at_old_chi = line.at(theta);
  if (out.at_old_chi.status != eos::EosStatus::kOk) return out;
  const eos::MixtureConstants& k = f.k.eos;
  out.r_n = out.at_old_chi.r;
  out.inv_theta = 1.0 / theta;
  out.inv_solid = 1.0 / (1.0 - theta);
  // r_n(theta): T1 ~ rho1^(gamma1 - 1), T2 ~ rho2^gamma2 at fixed chi_n (eq. 6, 11, 14)
  out.drn = -(k.gas.gamma - 1.0) * out.inv_theta - k.solid.gamma * out.inv_solid;
  // heat exchange (eq. 18): beta and its slope through k_eff
  const HeatExchangeConstants& kh = f.k.heat;
  out.beta = 2.0 * c.kappa * f.dt * heat_transfer_coefficient(kh, theta) / f.rho;
  out.dbeta = -out.beta * (kh.k2 - kh.k1) / (kh.k2 * theta + kh.k1 * (1.0 - theta));
  // compaction (eq. 23): psi0 and its slope, zero at and below theta0
  const CompactionConstants& kc = f.k.compaction;
  out.psi = psi0(kc, theta, theta0);
  out.dpsi = theta > theta0
                 ? kc.psi00 * ((1.0 - 2.0 * theta) * (theta - theta0) + theta * (1.0 - theta))
                 : 0.0;
  out.valid = std::isfinite(out.r_n);
  return out;
}

struct Residual {
  bool valid = false;
  std::array<double, 2> F{};  // F1, F2
  std::array<double, 4> J{};  // dF1/dtheta, dF1/dr, dF2/dtheta, dF2/dr (row major)
};

/// F and J at (theta, r), theta's part in `a`. chi = chi_n + dchi, dchi = (r - r_n)/kappa,
/// moves T1 by e^(k1 dchi) and T1/T2 to e^r (eq. 6); p1 scales with T1, p2 is linear in T2
/// (eq. 11, 14): two exponentials, no further EOS evaluation.
Residual residual(const Frame& f, const Coefficients& c, const AtTheta& a, double theta, double r) {
  Residual out;
  const eos::Forces& F0 = a.at_old_chi;
  const eos::MixtureConstants& k = f.k.eos;
  const double dchi = (r - a.r_n) * c.inv_kappa;
  const double e1 = std::exp(c.k1 * dchi);
  const double er = std::exp(r), inv_er = 1.0 / er;
  const double T1 = F0.T1 * e1, p1 = F0.p1 * e1, T2 = T1 * inv_er;
  const double p2 = F0.p2 + F0.dp2_dT2 * (T2 - F0.T2);
  const double inv_rho = 1.0 / f.rho;
  const double Pi0 = (p2 - p1 - F0.work) * inv_rho;
  // Pi0 (eq. 8): its slopes in theta at fixed chi and in chi at fixed theta
  const double dPi0_dtheta =
      (F0.dPi0_dtheta_cold + (k.solid.gamma + 1.0) * F0.dp2_dT2 * T2 * a.inv_solid +
       k.gas.gamma * p1 * a.inv_theta) *
      inv_rho;
  const double dPi0_dchi = -(F0.dp2_dT2 * T2 * c.k2 + p1 * c.k1) * inv_rho;
  const double sinh_r = 0.5 * (er - inv_er), cosh_r = 0.5 * (er + inv_er);

  out.F[0] = theta - f.theta_old + f.dt * Pi0 * a.psi;
  out.F[1] = r - a.r_n + a.beta * sinh_r;
  // chi(theta, r): dchi/dtheta = -drn/kappa, dchi/dr = 1/kappa
  out.J[0] = 1.0 + f.dt * ((dPi0_dtheta - dPi0_dchi * a.drn * c.inv_kappa) * a.psi + Pi0 * a.dpsi);
  out.J[1] = f.dt * a.psi * dPi0_dchi * c.inv_kappa;
  out.J[2] = -a.drn + a.dbeta * sinh_r;
  out.J[3] = 1.0 + a.beta * cosh_r;
  out.valid = T1 > 0.0 && T2 > 0.0 && std::isfinite(out.F[0]) && std::isfinite(out.F[1]) &&
              std::isfinite(out.J[0]) && std::isfinite(out.J[1]) && std::isfinite(out.J[2]) &&
              std::isfinite(out.J[3]);
  return out;
}

/// chi and the forces at (theta, r): the state the update carries on (forces_thermo).
void state_at(const Frame& f, const Coefficients& c, const AtTheta& a, double r, double& chi,
              eos::Forces& forces) {
  chi = f.chi_old + (r - a.r_n) / c.kappa;
  forces = eos::shift_chi(f.k.eos, a.at_old_chi, f.rho, f.c, chi - f.chi_old);
}

/// One point of the iteration: (theta, r), its theta part and F, J there.
struct Point {
  double theta = 0.0, r = 0.0;
  AtTheta a;
  Residual x;
};

/// r on F2 = 0 at the point's theta (F2 involves no further EOS evaluation once theta is fixed:
/// scalar Newton from `r_guess` to `tolerance` in r, heat_exchange.hpp), and F, J there. False
/// when it does not converge.
bool onto_curve(const Frame& f, const Coefficients& c, Point& p, double r_guess, double tolerance,
                int& heat_iterations) {
  const RatioSolve s = solve_temperature_ratio(p.a.r_n, p.a.beta, tolerance,
                                               f.levels.solver.max_iterations, r_guess);
  heat_iterations += s.iterations;
  if (!s.converged) return false;
  p.r = s.x;
  p.x = residual(f, c, p.a, p.theta, p.r);
  return p.x.valid;
}

}  // namespace

int sign_of_g(const std::array<double, 2>& F, const std::array<double, 4>& J) {
  const bool known =
      F[1] == 0.0 || (std::abs(F[1]) <= 0.5 && std::abs(F[0]) > 4.0 * std::abs(J[1] * F[1]));
  if (!known) return 0;
  return F[0] > 0.0 ? 1 : (F[0] < 0.0 ? -1 : 0);
}

KineticResidual kinetic_residual(const Frame& f, double theta0, double theta, double r) {
  const Coefficients c = coefficients(f);
  const AtTheta a = at_theta(f, c, force_line(f), theta0, theta);
  if (!a.valid) return {};
  const Residual x = residual(f, c, a, theta, r);
  KineticResidual out;
  out.F = x.F;
  out.J = x.J;
  out.r_n = a.r_n;
  state_at(f, c, a, r, out.chi, out.forces);
  out.valid = x.valid && out.forces.status == eos::EosStatus::kOk;
  return out;
}

CoupledSolve coupled_kinetics(const Frame& f, double theta0) {
  CoupledSolve out;
  const double room = std::min(f.theta_old, 1.0 - f.theta_old);
  const double x_tol = f.levels.solver.tolerance * room;
  const double r_tol = f.levels.solver.tolerance;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const Coefficients c = coefficients(f);
  const eos::ForceLine line = force_line(f);
  // two points, the iterate and the trial, swapped rather than copied
  Point points[2];
  Point* p = &points[0];
  Point* q = &points[1];
  auto at = [&](Point& pt, double theta) {
    pt.theta = theta;
    pt.a = at_theta(f, c, line, theta0, theta);
    ++out.evaluations;
    return pt.a.valid;
  };
  auto done = [&](const Point& pt) {
    state_at(f, c, pt.a, pt.r, out.chi, out.forces);
    out.theta = pt.theta;
    out.converged = out.forces.status == eos::EosStatus::kOk;
    return out;
  };

  // the start: theta_n, r on F2 = 0 to kStartTolerance, or to the tolerance where that point
  // cannot tell the sign of G(theta_n)
  if (!at(*p, f.theta_old)) return out;
  if (!(p->a.psi > 0.0)) {
    // theta_n at or below theta0(p): psi0 = 0, so G(theta_n) = 0 and theta stays; r on F2 = 0
    const RatioSolve s =
        solve_temperature_ratio(p->a.r_n, p->a.beta, r_tol, f.levels.solver.max_iterations);
    out.heat_iterations += s.iterations;
    if (!s.converged) return out;
    p->r = s.x;
    return done(*p);
  }
  if (!onto_curve(f, c, *p, 0.0, kStartTolerance, out.heat_iterations)) return out;
  if (sign_of_g(p->x.F, p->x.J) == 0 && !onto_curve(f, c, *p, p->r, r_tol, out.heat_iterations))
    return out;
  // The bracket, exact as in the nested solve: G(theta_n) > 0 puts the root in
  // (max(theta0, 0), theta_n), where G(theta0) = theta0 - theta_n < 0; G(theta_n) < 0 in
  // (theta_n, 1), where G(1) = 1 - theta_n > 0. Every iterate's theta stays inside it, and every
  // point that tells the sign of G there (sign_of_g) narrows it.
  const double g_old = p->x.F[0];
  if (g_old == 0.0) {
    if (!onto_curve(f, c, *p, p->r, r_tol, out.heat_iterations)) return out;
    return done(*p);
  }
  double lo = g_old > 0.0 ? std::max(theta0, 0.0) : p->theta;
  double hi = g_old > 0.0 ? p->theta : 1.0;
  auto narrow = [&](double theta, int sign) {
    if (sign > 0) hi = std::min(hi, theta);
    if (sign < 0) lo = std::max(lo, theta);
  };
  double last_step = hi - lo;
  for (int it = 1; it <= f.levels.solver.max_iterations; ++it) {
    out.iterations = it;
    // Newton on the 2x2 system in (theta, r), Eigen's fixed-size LU
    const Residual& x = p->x;
    const Eigen::Matrix2d J{{x.J[0], x.J[1]}, {x.J[2], x.J[3]}};
    const Eigen::Vector2d step = J.partialPivLu().solve(-Eigen::Vector2d{x.F[0], x.F[1]});
    if (!step.allFinite()) return out;
    // converged in theta: the Newton step below the nested solve's tolerance; r then on F2 = 0
    // to its tolerance (a scalar step or two from r + dr, no EOS evaluation)
    if (std::abs(step[0]) <= std::max(x_tol, 4.0 * kEps * p->theta)) {
      if (std::abs(step[1]) <= std::max(r_tol, 4.0 * kEps * std::abs(p->r))) return done(*p);
      if (!onto_curve(f, c, *p, p->r + step[1], r_tol, out.heat_iterations)) return out;
      return done(*p);
    }
    // the Newton step, kept when it stays in the bracket and at most halves the previous step
    // in theta
    const double next = p->theta + step[0];
    if (next > lo && next < hi && std::abs(step[0]) <= 0.5 * last_step) {
      if (!at(*q, next)) return out;
      q->r = p->r + step[1];
      q->x = residual(f, c, q->a, q->theta, q->r);
      if (!q->x.valid) return out;
      narrow(q->theta, sign_of_g(q->x.F, q->x.J));
      last_step = std::abs(step[0]);
      std::swap(p, q);
      if (p->x.F[0] == 0.0 && p->x.F[1] == 0.0) return done(*p);
      continue;
    }
    // safeguard: bisect the bracket, r from the tangent where that point tells the sign of G,
    // else r on F2 = 0 there
    ++out.bisections;
    const bool last = !(hi - lo > std::max(x_tol, 4.0 * kEps * p->theta));
    if (!at(*q, 0.5 * (lo + hi))) return out;
    const double r_tangent = p->r - (x.F[1] + x.J[2] * (q->theta - p->theta)) / x.J[3];
    int sign = 0;
    if (!last && r_tangent * q->a.r_n > 0.0 && std::abs(r_tangent) < std::abs(q->a.r_n)) {
      q->r = r_tangent;
      q->x = residual(f, c, q->a, q->theta, q->r);
      if (q->x.valid) sign = sign_of_g(q->x.F, q->x.J);
    }
    if (sign == 0) {
      if (!onto_curve(f, c, *q, r_tangent, r_tol, out.heat_iterations)) return out;
      sign = q->x.F[0] > 0.0 ? 1 : (q->x.F[0] < 0.0 ? -1 : 0);
    }
    last_step = std::abs(q->theta - p->theta);
    std::swap(p, q);
    if (last || sign == 0) return done(*p);
    narrow(p->theta, sign);
  }
  return out;
}

}  // namespace ver
