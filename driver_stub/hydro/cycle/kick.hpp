// Momentum: cell stresses sigma_xx = sum_m f_m (s_xx - p)_m - q, node forces from their
// differences, node masses from the two neighbouring cells, and the velocity update (kick)
// with the boundary conditions.
#pragma once

#include <vector>

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// sigma (per cell) and node masses of the current state.
void stresses_and_masses(const Hydro& h, std::vector<double>& sigma,
                         std::vector<double>& node_mass);

/// u += dt_kick F / M, boundary conditions applied (walls u = 0; inflow and transmissive
/// impedance implicitly); the work of the boundary tractions is added to the balance.
void kick(Hydro& h, double dt_kick);

/// The node velocities at the current time t (u is at t - dt_prev / 2):
/// u + dt_prev / 2 * a(t), for output and the kinetic energy.
std::vector<double> velocity_now(const Hydro& h);

}  // namespace ver::hydro
