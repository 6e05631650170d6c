// Compaction kinetic (eq. 4, 9, 23): d theta/dt = -psi, psi = Pi0 psi0.
#pragma once

#include <cmath>

namespace ver {

struct CompactionConstants {
  double theta00 = 0.0;  // starting volume concentration
  double pc = 0.0;       // critical pressure, GPa
  double nc = 0.0;       // exponent
  double psi00 = 0.0;    // rate constant, (10 us)/cm^2
};

/// theta0(p) of eq. 23: theta00 up to pc, then theta00 (pc/p)^nc, which falls smoothly to zero
/// (the report only says "drops quickly and smoothly to zero with a polynomial of exponent nc";
/// this closure is the project's choice, docs/model.md section 2).
inline double theta0_of_pressure(const CompactionConstants& k, double p) {
  if (!(p > k.pc)) return k.theta00;
  return k.theta00 * std::exp(k.nc * std::log(k.pc / p));
}

/// psi0 of eq. 23: psi00 theta (1-theta)(theta - theta0) above theta0, else 0.
inline double psi0(const CompactionConstants& k, double theta, double theta0) {
  if (!(theta > theta0)) return 0.0;
  return k.psi00 * theta * (1.0 - theta) * (theta - theta0);
}

}  // namespace ver
