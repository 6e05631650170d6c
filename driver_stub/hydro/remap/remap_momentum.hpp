// The momentum part of the remap on the staggered grid: a node's control volume is half of each
// neighbouring cell, so the mass crossing the centre of cell j is (Phi_j + Phi_j+1) / 2 of the
// face mass fluxes; it carries the upwind node's velocity (van Leer limited between nodes with
// mass). New node masses are the halves of the new cell masses: momentum is conserved exactly.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Before finish_materials: the Lagrangian node momenta and their fluxes (h.node_momentum; the
/// velocity each centre's flux carries in h.centre_u, blended towards donor cell by the factor
/// h.node_blend of the nodes whose loss would otherwise be negative), and
/// in h.node_ke the node kinetic energies 0.5 M u^2 plus what the fluxes carry in (0.5 Phi
/// u_face^2), less what they carry out, the boundary faces too.
void momentum_fluxes(Hydro& h);

/// After finish_materials: u = momentum / new node mass (0 on nodes without mass).
void finish_momentum(Hydro& h);

}  // namespace ver::hydro
