// The node momentum of the 2D remap on the staggered grid (docs/host2d.md, "Remap"), the 1D
// host's rule in each split sweep: a node's control volume is a quarter of each of its (up to
// four) cells, so its mass is a quarter of theirs; in a sweep the mass crossing the dual face
// between two nodes of a line (through the centres of the cells between them) is a quarter of
// the four face mass fluxes around it, half of the two at the mesh's edge, and it carries the
// upwind node's velocity, van Leer limited between nodes with mass (or not: donor cell). The new
// node masses are the quarters of the new cell masses: momentum is conserved exactly.
#pragma once

#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// The node masses of the current cell masses (a quarter of each cell's).
void node_masses(const State2d& s, std::vector<double>& mass);

/// Before the sweeps: the Lagrangian node masses, momenta and kinetic energies 0.5 M u^2.
void begin_momentum(const State2d& s, Remap2dWork& w);

/// After a sweep's material fluxes (w.face_mass): moves momentum and the kinetic energy the
/// fluxes carry (0.5 Phi u_face^2) between the nodes, counts what leaves through the mesh's
/// edges in the balance, then sets the node masses from the new cell masses and
/// u = momentum / mass (0 on a node without mass).
void momentum_sweep(State2d& s, const Axis& axis, Remap2dWork& w, bool second_order);

}  // namespace ver::hydro2d
