// The Eulerian remap of a cycle (docs/host.md, "Remap"): after the Lagrangian step, every
// material's volume, mass, energy, stress deviator and extra variables (by their IADVCT flag)
// and the node momentum go back to the fixed grid by second-order (van Leer limited) upwind
// fluxes; mixed cells are split at 1D material interfaces.
#pragma once

#include "driver_stub/hydro/hydro.hpp"

namespace ver::hydro {

/// Remaps state (moved grid x, velocities u, material fields) to state.x_fixed; boundary
/// inflow and outflow are added to the balance.
CycleFailure remap(Hydro& h, double dt);

}  // namespace ver::hydro
