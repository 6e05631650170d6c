// DeBar's correction of the remap (docs/host.md, "Remap"): the momentum remap on the staggered
// grid conserves momentum, not kinetic energy; per node, the kinetic energy before the remap plus
// what the fluxes carried in (0.5 Phi u_face^2), less what they carried out, minus the kinetic
// energy after it is what the remap dissipated there (>= 0 for donor-cell fluxes:
// 0.5 M_old Phi / M_new (u - u_face)^2 at a node that receives mass). It goes back into the
// internal energy of the two cells around the node by their shares of the node's mass (half of
// each cell's new mass), and within a cell to its materials by mass (the same specific energy to
// each), so that the remap conserves total energy (internal + 0.5 M u^2 of the half-step
// velocities it moves) to round-off. For VER the heat enters e, and EOSVEV in energy form then
// puts it into the entropy (as the viscous heating does).
#pragma once

#include "driver_stub/hydro/hydro.hpp"

namespace ver::hydro {

/// After finish_momentum (h.node_ke holds the Lagrangian kinetic energies and boundary terms of
/// momentum_fluxes): counts the loss in the balance and, with `debar on`, returns it to the
/// cells' internal energy. A node left without mass (every neighbour emptied by vfmin) cannot
/// take its share: that part is counted as removed energy.
void return_kinetic_energy(Hydro& h);

}  // namespace ver::hydro
