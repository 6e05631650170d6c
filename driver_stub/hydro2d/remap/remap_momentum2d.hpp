// The node momentum of the 2D remap on the staggered grid (docs/host2d.md, "Remap"), the 1D
// host's rule in each split sweep: every cell gives each of its four corners a share of its
// mass (the Lagrangian step's weights: axisymmetric (2 r_n + r_o) / (6 (r_i + r_{i+1})), the
// node's and the other column's radii; planar 1/4); in a sweep the mass crossing the dual
// face between two nodes of a line (through the centres of the cells between them) is the
// combination of the cell faces' mass fluxes that moves exactly those shares (r sweep, per
// cell row: b Phi_i + a Phi_{i+1}, a and b the cell's left and right corner shares; z sweep,
// per cell column: w (Phi_j + Phi_{j+1}), w the column's share of the node), half of the edge
// face's flux at the mesh's edge (z: 2 w), and it carries the upwind node's velocity, van Leer
// limited between nodes with mass (or not: donor cell). The new node masses are the shares of
// the new cell masses: momentum is conserved exactly.
#pragma once

#include "driver_stub/hydro2d/remap/remap2d.hpp"
#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// The share of cell column i's mass that each of its left (right = false) or right corners
/// gets (the Lagrangian step's corner weights).
double corner_share(const RzMesh& mesh, int i, bool right);

/// The node masses of node rows [j0, j1) from the current cell masses (their corner shares),
/// each node's gathered from its up to four cells in cell order.
void remap_node_mass_rows(const State2d& s, int j0, int j1, double* mass);

/// The node masses of the current cell masses (their corner shares), by node rows on the pool
/// when there is one (the same sums on any thread count).
void remap_node_masses(const State2d& s, std::vector<double>& mass,
                       hydro::BlockPool* pool = nullptr);

/// Before the sweeps: the Lagrangian node masses, momenta and kinetic energies 0.5 M u^2.
void begin_momentum(const State2d& s, Remap2dWork& w, hydro::BlockPool* pool = nullptr);

/// After a sweep's material fluxes (w.face_mass): moves momentum and the kinetic energy the
/// fluxes carry (0.5 Phi u_face^2) between the nodes, counts what enters (an inflow's
/// velocity, or the edge node's) and leaves (the edge node's) through the mesh's edges in the
/// balance, then sets the node masses from the new cell masses and
/// u = momentum / mass (0 on a node without mass).
void momentum_sweep(State2d& s, const Axis& axis, const Remap2dOptions& options, Remap2dWork& w);

}  // namespace ver::hydro2d
