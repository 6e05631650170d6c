// Shock Hugoniots from the Rankine-Hugoniot conditions, initial state (rho0, p0, e = 0):
//   e = (p + p0)/2 (v0 - v),  up = sqrt((p - p0)(v0 - v)),  Us = v0 sqrt((p - p0)/(v0 - v)).
// kPte: the porous mixture in pressure-temperature equilibrium behind the shock (report 5.2,
// Fig. 2); kSolid: the solid phase alone from its reference density.
#pragma once

#include <vector>

#include "eos_module/mixture.hpp"

namespace ver::eos {

enum class HugoniotKind { kPte, kSolid };

struct HugoniotPoint {
  EosStatus status = EosStatus::kOk;
  int iterations = 0;  // outer temperature iterations
  double p = 0.0;      // GPa
  double rho = 0.0;    // g/cm3
  double Us = 0.0;     // km/s
  double up = 0.0;     // km/s
  double T = 0.0;      // K
  double e = 0.0;      // (km/s)^2
  double theta = 0.0;  // gas volume fraction (0 for kSolid)
  double rho2 = 0.0;   // solid density, g/cm3
};

/// Initial state of a Hugoniot: porous density and gas mass fraction (c0 = 0 for kSolid).
struct HugoniotOrigin {
  double rho0 = 0.0;
  double c0 = 0.0;
};

HugoniotOrigin origin(const MixtureConstants& k, HugoniotKind kind, double rho0_porous,
                      double c0_porous);

/// The state behind a shock of pressure p.
HugoniotPoint hugoniot_point(const MixtureConstants& k, const HugoniotOrigin& o, double p,
                             const SolverOptions& options = {});

/// n points log-spaced in [p_min, p_max].
std::vector<HugoniotPoint> hugoniot(const MixtureConstants& k, const HugoniotOrigin& o,
                                    double p_min, double p_max, int n,
                                    const SolverOptions& options = {});

}  // namespace ver::eos
