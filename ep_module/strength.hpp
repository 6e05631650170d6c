// Rate-sensitive strength of the solid (eq. 2, 3, 15): Maxwell-type relaxation of the solid's
// stress deviator with tau(s) = tau0 exp(D0/s) / (N0 + M eps), eps = s/(2 G2), H = 0.
#pragma once

#include "common/roots.hpp"
#include "ep_module/derived.hpp"

namespace ver {

struct StrengthConstants {
  RelaxationFit compression;  // used for p >= 0
  RelaxationFit tension;      // used for p < 0 (report 3.2)
  double N0 = 0.0;
  double M = 0.0;
};

/// ln(dt / tau(s)) of eq. 15, evaluated in logarithms so that exp(D0/s) never overflows.
double log_dt_over_tau(const RelaxationFit& fit, double N0, double M, double G, double s,
                       double dt);

using ReturnSolve = RootResult;  // x = s, the stress intensity at n+1, GPa

/// Implicit return ds/dt = -s/tau(s) over dt from the elastic trial intensity s_trial:
/// s + dt s / tau(s) = s_trial, solved for ln(s / s_trial) <= 0 by safeguarded Newton from the
/// elastic trial (strength.cpp).
ReturnSolve stress_return(const RelaxationFit& fit, double N0, double M, double G, double s_trial,
                          double dt, double tolerance, int max_iterations);

}  // namespace ver
