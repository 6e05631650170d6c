// The Hugoniot of a P-alpha material computed directly from the model (Herrmann's
// construction): a single shock from the initial state (rho00 = R0, e = e0, p00) to a pressure
// p > Pe ends on the crush curve, alpha = alpha_c(p) (1 above Ps), and satisfies
//   e - e0 = (p + p00) / 2 (1/rho00 - 1/rho),   p = p_s(alpha rho, e) / alpha,
// one equation in the solid density (p_s grows with rho_s both directly and through e: one
// root, bracketed). The shock and particle velocities follow from the jump conditions.
// Used by the tests and the comparison plots, never by the cycle.
#pragma once

#include "driver_stub/hydro/materials/p_alpha.hpp"

namespace ver::hydro {

struct PAlphaHugoniotPoint {
  double p = 0.0, rho = 0.0, alpha = 1.0, e = 0.0;  // host units
  double us = 0.0, up = 0.0;                        // cm/s
  bool ok = false;
};

/// The state behind a shock to pressure p (p > Pe) from (R0, e0, p00 = p0/alpha0).
PAlphaHugoniotPoint p_alpha_hugoniot_at_pressure(const PAlpha& model, double e0, double p);

/// The state behind a shock with particle velocity up (relative to the material ahead).
PAlphaHugoniotPoint p_alpha_hugoniot_at_velocity(const PAlpha& model, double e0, double up);

}  // namespace ver::hydro
