// The corner forces of the compatible Lagrangian step (docs/host2d.md section 3).
//  - Pressure: f_ck = p_c dV_c/dx_k, the derivative of the cell's exact volume (the
//    control-volume form), so that the forces' work is the cell's p dV.
//  - Edge viscosity (Caramana, Shashkov & Whalen, J. Comput. Phys. 144 (1998) 70, eq. 2.12 and
//    section 4): on every edge (a, b) of a cell that is compressed along itself
//    (du . dx < 0, du = u_b - u_a) a force q_e A_e du/|du| on a and the opposite on b, with
//    q_e = rho_c (q_quad |du| + q_lin c_c) |du| (1 - psi_e); A_e is the median segment from the
//    edge's midpoint to the cell centre (axisymmetric: swept at the radius (2 r_e + r_opp) / 3
//    of the edge's share of the node masses, so a planar flow keeps its symmetry); psi_e the
//    limiter max(0, min((R_- + R_+)/2, 2 R_-, 2 R_+, 1)) of the ratios of the neighbouring
//    edges' velocity gradients along the same mesh line to this edge's (mirrored across an
//    axis or a wall). A linear velocity field (a uniform implosion u = -alpha r) has
//    R = 1, psi = 1 and no viscosity; its work is never positive to first order (heating).
#pragma once

#include <array>

#include "driver_stub/hydro2d/cycle/setup2d.hpp"
#include "driver_stub/hydro2d/mesh/rz_mesh.hpp"

namespace ver::hydro2d {

/// fp[8 c + 2 k] = p_c dV_c/dr_k and fp[8 c + 2 k + 1] = p_c dV_c/dz_k at positions (r, z);
/// v[c] the cells' volumes there; rows [j0, j1).
void pressure_forces(const RzMesh& mesh, int j0, int j1, const double* r, const double* z,
                     const double* p_cell, double* fp, double* v);

/// The velocities and positions the viscosity reads, and its coefficients.
struct ViscosityInput {
  const double *r, *z, *ur, *uz;
  const double *rho_cell, *c_cell;
  const std::array<Boundary2d, 4>* sides;
  const Control2d* control;
};

/// fq as fp for the edge viscosity; q_cell[c] the largest edge q of the cell, dyn/cm2; rows
/// [j0, j1).
void edge_viscosity(const RzMesh& mesh, int j0, int j1, const ViscosityInput& in, double* fq,
                    double* q_cell);

}  // namespace ver::hydro2d
