// Boundary conditions of the two mesh ends (docs/host.md): free surface (zero traction, void
// outside), rigid wall (u = 0), inflow of a given state and transmissive (acoustic, absorbing):
// the exterior traction is -(p_ext + n Z (u_b - u_ext)) with n the outward normal, Z the
// exterior impedance rho c_L, the boundary velocity u_b taken implicitly.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Fills `side` from the deck (the inflow state through the material's EOS) after the
/// initial state is known.
void setup_boundary(Hydro& h, const Boundary& spec, bool left_side, BoundarySide& side);

/// The impedance of the exterior: the inflow's, or for a transmissive side the boundary
/// cell's current rho c_L; 0 for a free side.
double boundary_impedance(const Hydro& h, const BoundarySide& side, int cell);

}  // namespace ver::hydro
