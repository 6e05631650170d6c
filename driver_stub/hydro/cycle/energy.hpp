// The energy update of the Lagrangian step, per material: the work done on the material,
//   M de = (s_xx(n+1/2) - p(n+1/2) - q(n)) dV_m,  s(n+1/2) = (s(n) + s(n+1)) / 2,
//   q(n) = (q(n-1/2) + q(n+1/2)) / 2 (the viscosity of the two forces the nodes felt),
// with the time-centred pressure from a predictor EOS call at (rho(n+1), e*) and the
// linearisation p(e) = p* + (dp/de)_rho (e - e*) (exact for Mie-Grueneisen and the ideal gas;
// for VER the hooks' (dp/dT)/(de/dT)). `energy = explicit` uses p(n) only. Then the fields
// take the volumes, densities and energies at n+1.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

CycleFailure update_energy(Hydro& h);

}  // namespace ver::hydro
