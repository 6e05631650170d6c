// The Eulerian remap of a cycle (docs/host.md, "Remap"): after the Lagrangian step, every
// material's volume, mass, energy, stress deviator and extra variables (by their IADVCT flag)
// and the node momentum go back to the fixed grid by second-order (van Leer limited) upwind
// fluxes; mixed cells are split at 1D material interfaces.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Remaps state (moved grid x, velocities u, material fields) to state.x_fixed; boundary
/// inflow and outflow are added to the balance; the kinetic energy the momentum remap removes
/// goes back into the internal energy (`debar on`, remap_energy.hpp; every node's loss >= 0,
/// remap_momentum.hpp), the Lagrangian step's work in mixed and void cells is completed
/// (complete_lagrangian_work), and the stress power of the Lagrangian state at n+1 is kept for
/// centre_remap_energy (dt: the step just taken).
CycleFailure remap(Hydro& h, double dt);

}  // namespace ver::hydro
