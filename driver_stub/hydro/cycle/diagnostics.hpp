// Conservation diagnostics: total mass, internal and kinetic energy, and the balances against
// the boundary fluxes, the boundary work and the removed material.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

struct Totals {
  double mass = 0.0;      // g (per cm2)
  double internal = 0.0;  // erg
  double kinetic = 0.0;   // erg, with the node velocities at the current time
};

Totals totals(const Hydro& h);

struct BalanceReport {
  double mass_error = 0.0;    // (M - M0 - in + out + removed) / M0
  double energy_error = 0.0;  // (E - E0 - W - in + out + removed) / max(|E0|, |W| + in, ...)
  Totals now;
};

BalanceReport balance(const Hydro& h);

}  // namespace ver::hydro
