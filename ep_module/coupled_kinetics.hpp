// Backward-Euler compaction and heat exchange of one cell as one Newton system (kinetic
// compaction with kinetic heat exchange, the full model). Unknowns theta and r = ln(T1/T2) at
// n+1, residuals (eq. 4, 5, 9, 18, 23)
//   F1 = theta - theta_n + dt Pi0(theta, chi) psi0(theta),
//   F2 = r - r_n(theta) + beta(theta) sinh(r),
// where r_n(theta) is ln(T1/T2) at (theta, chi_n), chi = chi_n + (r - r_n(theta))/kappa and
// beta = 2 kappa dt h(theta)/rho (heat_exchange.hpp). r rather than chi: F2 is then the
// dimensionless, convex-concave scalar equation of the nested solve, and T1/T2 from 1 to 1e4
// is r from 0 to 9 (chi spans many decades with c); the Jacobian is analytic in both.
#pragma once

#include <array>

#include "eos_module/mixture.hpp"
#include "ep_module/frame.hpp"

namespace ver {

/// F and its Jacobian at one (theta, r): a pure function of the frame and its arguments.
struct KineticResidual {
  bool valid = false;         // the EOS evaluated at both chi_n and chi
  std::array<double, 2> F{};  // F1, F2
  std::array<double, 4> J{};  // dF1/dtheta, dF1/dr, dF2/dtheta, dF2/dr (row major)
  double chi = 0.0;           // chi at (theta, r)
  double r_n = 0.0;           // ln(T1/T2) at (theta, chi_n)
  eos::Forces forces;         // at (theta, chi)
};

KineticResidual kinetic_residual(const Frame& f, double theta0, double theta, double r);

/// The sign of G(theta) = F1(theta, r(theta)), r(theta) the root of F2 = 0 at that theta, from F
/// and J at a point (theta, r) off that curve, or 0 when the point cannot tell. F2 rises in r
/// with slope J22 = 1 + beta cosh r >= 1, so |r - r(theta)| <= |F2|; F1 moves with r at the
/// slope J12 = dt psi0 dPi0/dchi / kappa, whose two terms scale with T1 and T2, i.e. by at most
/// e^|dr| <= 1.65 over |dr| <= 1/2: |G - F1| <= 1.65 |J12 F2|. With |F2| <= 1/2 and |F1| above
/// 4 |J12 F2|, F1 has G's sign.
int sign_of_g(const std::array<double, 2>& F, const std::array<double, 4>& J);

struct CoupledSolve {
  double theta = 0.0, chi = 0.0;
  eos::Forces forces;       // at (theta, chi)
  int iterations = 0;       // Newton (or bisection) steps in (theta, r)
  int evaluations = 0;      // EOS force evaluations along theta (one per trial point)
  int heat_iterations = 0;  // scalar Newton steps on F2 = 0 (start, bisections, the end)
  int bisections = 0;       // safeguard steps (bisections of the bracket) among `iterations`
  bool converged = false;
};

/// Newton on (theta, r) from the cell's state at n. theta_n at or below theta0 (psi0 = 0):
/// theta stays and F2 = 0 is solved for r alone. Otherwise r is solved on F2 = 0 at theta_n to
/// a loose step (scalar Newton, heat_exchange.hpp), enough for sign_of_g to tell the sign of
/// G(theta_n) (else to the tolerance); from there every step is the 2x2 Newton step in (theta,
/// r), with no inner solve. Safeguard: theta stays in the nested solve's exact bracket
/// (theta0, theta_n) or (theta_n, 1), chosen by the sign of G(theta_n) and narrowed by every
/// point whose sign of G is known; a Newton step that leaves it or does not halve the previous
/// theta step is replaced by bisection (r from the tangent where that point tells G's sign,
/// else on F2 = 0). Converged when the Newton step in theta is below the nested solve's
/// tolerance, tol min(theta_n, 1 - theta_n); r then on F2 = 0 to tol. Otherwise (iteration
/// cap, an EOS failure) not converged, and the caller falls back to the nested solve.
CoupledSolve coupled_kinetics(const Frame& f, double theta0);

}  // namespace ver
