// Node masses of the 2D host (docs/host2d.md section 3): every cell gives each of its four
// nodes the share w_cn = (integral over the cell of phi_n dV) / V_c of its mass, phi_n the
// bilinear shape function of node n, on the fixed mesh. Axisymmetric, for the cell
// [r_i, r_{i+1}] x [z_j, z_{j+1}]: w = (2 r_n + r_o) / (6 (r_i + r_{i+1})), r_o the cell's other
// column (on the axis 1/6 and 1/3); planar: 1/4. These are the weights of the volume
// derivatives dV_c/dz_n, so a flow along z gets the same acceleration on every node of a row
// (the axis node included: planar symmetry), and the node masses add up to the cells' masses.
// The weights are those of the fixed mesh, so in Lagrangian mode a node's mass stays constant
// (the kinetic energy then changes exactly by the forces' work).
#pragma once

#include <vector>

#include "driver_stub/hydro2d/cycle/state2d.hpp"

namespace ver::hydro2d {

/// The share of cell (i, j)'s mass that its corner k (0 (i, j), 1 (i + 1, j), 2 (i + 1, j + 1),
/// 3 (i, j + 1)) gets.
double corner_weight(const RzMesh& mesh, int i, int k);

/// Node masses from the cells' masses (all materials), g; `mass` is resized to the nodes.
void node_masses(const State2d& s, std::vector<double>& mass);

/// node_masses on the node rows [j0, j1) only (mass: one value per node of the mesh), each node
/// gathered from its cells in cell order, for threads over rows of nodes.
void node_mass_rows(const State2d& s, int j0, int j1, double* mass);

}  // namespace ver::hydro2d
