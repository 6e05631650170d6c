// Inter-phase heat exchange (eq. 5, 9, 18): d chi/dt = -omega, omega = Psi omega0,
// omega0 = 2 (h/rho)(T1 + T2)/(T1 T2), h = As k_eff / d0^2, k_eff = k1 k2/(k2 theta + k1
// (1-theta)).
//
// With Psi = (T1 - T2)/2, omega = (h/rho)(T1/T2 - T2/T1) = (2h/rho) sinh(r), r = ln(T1/T2). At
// fixed rho, S and theta, r is linear in chi: r = r_n + kappa (chi - chi_n) with
// kappa = 1/(2 c cvg) + 1/(2 (1-c) cvs). Backward Euler over dt is then the scalar equation
//   r + beta sinh(r) = r_n,   beta = 2 kappa dt h / rho >= 0,
// whose root lies between 0 and r_n (and within asinh(|r_n|/beta) of 0): Newton from that bound
// converges monotonically (the left side is convex for r > 0, concave for r < 0). beta -> inf
// is the instantaneous temperature equilibrium, beta = 0 the adiabatic limit.
#pragma once

#include <algorithm>
#include <cmath>

#include "common/roots.hpp"

namespace ver {

struct HeatExchangeConstants {
  double k1 = 0.0;  // gas conductivity, model units g cm / (10 us)^3 / K
  double k2 = 0.0;  // solid conductivity
  double As = 0.0;  // dimensionless coefficient
  double d0 = 0.0;  // structure size, cm
};

/// h of eq. 18, power per volume and kelvin (model units).
inline double heat_transfer_coefficient(const HeatExchangeConstants& k, double theta) {
  const double k_eff = k.k1 * k.k2 / (k.k2 * theta + k.k1 * (1.0 - theta));
  return k.As * k_eff / (k.d0 * k.d0);
}

using RatioSolve = RootResult;  // x = r

/// Root of r + beta sinh(r) = r_n (|dr| <= tolerance, at most max_iterations Newton steps).
/// Newton starts from `guess` when it lies between 0 and the bound (a nearby root, e.g. the
/// previous trial's), else from the bound; from the near side of the root the first step lands
/// beyond it (convexity) and the iterate is kept within [0, bound], so it stays monotone after.
inline RatioSolve solve_temperature_ratio(double r_n, double beta, double tolerance,
                                          int max_iterations, double guess = 0.0) {
  RatioSolve out;
  if (r_n == 0.0 || beta == 0.0) {
    out.x = r_n;
    out.converged = true;
    return out;
  }
  const double sign = r_n > 0.0 ? 1.0 : -1.0;
  const double bound = std::min(std::abs(r_n), std::asinh(std::abs(r_n) / beta));
  // from the bound: on the far side of the root from 0, monotone Newton
  double r = guess * sign > 0.0 && guess * sign < bound ? guess : sign * bound;
  for (int it = 1; it <= max_iterations; ++it) {
    out.iterations = it;
    const double ex = std::exp(r), inv = 1.0 / ex;  // sinh and cosh from one exponential
    const double f = r + beta * 0.5 * (ex - inv) - r_n;
    const double step = f / (1.0 + beta * 0.5 * (ex + inv));
    r -= step;
    if (r * sign < 0.0) r = 0.0;             // safeguard: the root never changes sign
    if (r * sign > bound) r = sign * bound;  // nor leaves the bound
    if (std::abs(step) <= tolerance) {
      out.x = r;
      out.converged = true;
      return out;
    }
  }
  out.x = r;
  return out;
}

}  // namespace ver
