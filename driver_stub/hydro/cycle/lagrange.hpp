// The Lagrangian move of a cycle: nodes advance by dt u (u at the half step), cell volumes,
// the half-step artificial viscosity q = rho (q_quad Du^2 + q_lin c |Du|) in compression, the
// mixed-cell volume sharing, and per material the density at n+1 and the half-step strain rate
// D (6 components; in 1D only D11 = dV_m / (V_m dt) is nonzero).
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Fills h.v_old, h.v_new, h.q_new and each material's scratch vol_new, rho_new, d; moves
/// state.x. Fails (nothing else changed but x) when a cell or material volume is not positive.
CycleFailure lagrange_move(Hydro& h, double dt);

}  // namespace ver::hydro
