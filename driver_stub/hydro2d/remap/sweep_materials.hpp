// The material part of one split sweep (docs/host2d.md, "Remap"), the 1D host's rules along
// the sweep's lines: each material's mass, internal energy (mass-weighted), stress deviator
// (volume-weighted) and extra variables by IADVCT (0 by mass, 1 by volume, 2 kept, a cell new
// to the material taking the donor's) are carried by its face volume fluxes with values from a
// van Leer limited linear reconstruction along the line (first order next to a cell where the
// material is not pure, or the mesh's edge), then written back as the cells' new state.
#pragma once

#include "driver_stub/hydro2d/remap/remap2d.hpp"
#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// Applies the fluxes of w.mats[k].face_vol, fills w.face_mass (the total mass flux per face)
/// and adds what enters (from the edges' exterior, Remap2dOptions::edges) and leaves through
/// the mesh's edges to the balance; then each cell takes its new
/// volume (the last sweep: the fixed one, volume fractions below vf_min removed and counted,
/// round-off overfills and gaps below 1e-9 closed as in 1D, then mass fractions below
/// mf_min discarded into the cell's other materials: trace_discard.hpp) and w.v_cur follows.
void material_sweep(State2d& s, const std::vector<hydro::Material>& materials, const Axis& axis,
                    const Remap2dOptions& options, Remap2dWork& w, bool last);

}  // namespace ver::hydro2d
