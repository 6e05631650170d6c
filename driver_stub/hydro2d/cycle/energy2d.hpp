// The materials' state at n + 1 from the Lagrangian step's work (docs/host2d.md section 3).
// The cell's internal energy changes by exactly minus the work its corner forces do on the
// nodes over the step, dt sum_k f_ck . (u_k(n) + u_k(n+1)) / 2, so internal + kinetic energy
// is conserved to round-off. Among the materials of a cell (the 1D host's sharing rule,
// hydro::share_volume, applied to the moved cell's exact volume):
//  - each material does its own pressure work -p_m(n+1/2) dV_m;
//  - what the cell's pressure forces did beyond that (the compatible remainder: the forces'
//    volume change against the exact one, O(dt^3), and in a mixed cell the work of the mean
//    pressure against the materials' own) goes to the materials by mass;
//  - the viscous heat goes to the materials by mass (the edge viscosity is the cell density's;
//    by the share of the compression a zero-mass trace taking the whole compression by the
//    sharing rule took the whole heat: docs/host2d.md, "A hot trace");
//  - the stress deviator's work (deviator2d.hpp): each material the work of its share
//    V_m s_m / V_c of the cell's mean deviator (the forces are linear in it), the round-off rest
//    by mass.
// A material energy that comes out negative by round-off (below 1e-12 of the cell's specific
// energies and kinetic energy: the viscous work of velocity noise in a cold gas) is set to
// zero; the energy this adds is counted in balance.energy_removed (negative), so the balance
// stays exact.
#pragma once

#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

/// The materials' volumes (their shares of the moved cells, work.v1), densities and
/// energies at n + 1 from the corner forces (work.fp, work.fq), the velocities at n (work) and
/// n + 1 (state) and the predictor's pressures. A material volume that is not positive fails.
Failure2d update_materials(Host2d& h, double dt);

}  // namespace ver::hydro2d
