// DeBar's correction of the 2D remap (docs/host2d.md, "Remap"), the 1D host's rule: per node,
// the kinetic energy before the remap plus what the fluxes of both sweeps carried in
// (0.5 Phi u_face^2) less what they carried out, minus 0.5 M u^2 after it, is what the
// momentum remap dissipated there; it goes back into the internal energy of the node's cells
// by their shares of the node's mass (the corner shares of remap_momentum2d.hpp), and within
// a cell to its materials by mass (the same specific energy to each). In axisymmetric
// geometry the radial velocity of the nodes on the axis is set to 0 first (symmetry; radial
// momentum is not conserved in r-z), and that kinetic energy is part of the loss; so is the
// normal velocity of the nodes on a wall edge (the sweeps along the wall's normal give its
// nodes their upwind neighbours' velocity; the next Lagrangian step would set it to 0 and
// lose that energy uncounted).
#pragma once

#include <array>

#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// After the sweeps (w.node_mass the new node masses, s.ur, s.uz the remapped velocities):
/// counts the loss in s.balance.remap_ke_loss and, with `debar`, returns it to the cells
/// (s.balance.remap_ke_returned); a node without mass cannot take its share, which is counted
/// as removed energy. Returns the most negative loss of a node (0 if none), for the tests.
/// The nodes and the cells run by rows on the pool when there is one (the sums added chunk by
/// chunk in chunk order: the same on any thread count).
double return_kinetic_energy(State2d& s, Remap2dWork& w, bool debar,
                             const std::array<hydro::BoundarySide, 4>& edges,
                             hydro::BlockPool* pool = nullptr);

}  // namespace ver::hydro2d
