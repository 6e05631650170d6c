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

struct CoupledSolve {
  double theta = 0.0, chi = 0.0;
  eos::Forces forces;       // at (theta, chi)
  int iterations = 0;       // Newton (or bisection) steps in theta
  int evaluations = 0;      // EOS force evaluations (one per iterate)
  int heat_iterations = 0;  // scalar Newton steps on F2 = 0, warm-started by the 2x2 step
  bool converged = false;
};

/// Newton on (theta, r) from the cell's state at n. Each iterate holds theta and solves F2 = 0
/// for r exactly (F2 involves no further EOS evaluation once theta is fixed), started from the
/// previous iterate's 2x2 Newton prediction; the theta step is then the 2x2 Newton step (-F1
/// over the Schur complement dG/dtheta = J11 - J12 J21 / J22). Safeguard: the nested solve's
/// exact bracket (theta0, theta_n) or (theta_n, 1), chosen by the sign of F1 at theta_n, with
/// bisection when Newton leaves it or stalls. Converged when the step in theta is below the
/// nested solve's tolerance, tol min(theta_n, 1 - theta_n); otherwise not converged, and the
/// caller falls back to the nested solve.
CoupledSolve coupled_kinetics(const Frame& f, double theta0);

}  // namespace ver
