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

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// After finish_momentum (h.node_ke holds the Lagrangian kinetic energies and boundary terms of
/// momentum_fluxes): counts the loss in the balance and, with `debar on`, returns it to the
/// cells' internal energy. A node left without mass (every neighbour emptied by vfmin) cannot
/// take its share: that part is counted as removed energy.
void return_kinetic_energy(Hydro& h);

/// The remap's time centring (`debar on`): the remap moves the half-step velocities u(n+1/2),
/// the energy balance measures 0.5 M u^2 at n+1 with u(n+1/2) + dt/2 a(n+1), and the Lagrangian
/// step's work telescopes with the Lagrangian state's a(n+1), not the remapped state's; per
/// step that leaves dt/2 sum_j (sigma_j du_j)(remapped) - (sigma_j du_j)(Lagrangian) of kinetic
/// energy unaccounted. Before the remap: the Lagrangian cells' sigma du at n+1 (sigma with
/// p(n+1) from the energy step's linearisation p* + (dp/de)(e - e*), the deviator at n+1, q of
/// the step) into h.power_lagrange.
void lagrangian_stress_power(Hydro& h, double dt);

/// After lagrangian_stress_power (`debar on`): the Lagrangian step's energy update works per
/// material, M_m de_m = (s - p - q)_m dV_m with the volume-change sharing rule's dV_m, while the
/// node velocities see the cell's stress sigma = sum_m f_m (s - p)_m - q; in a cell with
/// several materials or void the two works differ (sum_m (s - p)_m (dV_m - f_m dV): the
/// materials' pressures differ; q dV_void is given to no one). Each cell gets the difference
///   dt/2 (sigma(n) + sigma(n+1)) du - sum_m M_m de_m
/// (sigma(n): the kick's, h.sigma; sigma(n+1) du: h.power_lagrange; M_m de_m:
/// h.work_materials) into its internal energy (materials by mass); 0 to round-off in a cell of
/// one material. The sum goes into the balance's remap_lagrangian_work.
void complete_lagrangian_work(Hydro& h, double dt);

/// After the end-of-cycle thermodynamics: each cell's share dt/2 (sigma du (remapped) -
/// sigma du (Lagrangian)) goes into its internal energy (materials by mass). The EOS values of
/// the cell are those before this small change until the next cycle's predictor.
void centre_remap_energy(Hydro& h, double dt);

}  // namespace ver::hydro
