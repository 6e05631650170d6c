// The volume fluxes of one split sweep, per material (docs/host2d.md, "Remap"): the volume a
// face sweeps leaves its donor cell (the upwind one) from the strip next to that face. In the
// sweep the donor is the rectangle whose faces along the sweep are moved by their swept
// volumes (the other two at their fixed or already remapped positions); a pure donor gives
// the strip to its material, a mixed one splits it by Youngs' PLIC (onion skin, the void
// last). A component whose two strips ask for more than it holds (the rectangle's volume is
// not the content's when the other direction moved too) gives the excess to the others.
#pragma once

#include "driver_stub/hydro2d/remap/remap2d.hpp"
#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// Fills every material's w.mats[k].face_vol for the sweep `axis`, the mesh's edges by their
/// exterior (Remap2dOptions::edges). False, with report.failure filled, when
/// a cell's fixed and shifted rectangles do not overlap, a face crosses the axis or a cell's
/// outflow exceeds its content.
bool partition_sweep(const State2d& s, const Axis& axis, const Remap2dOptions& options,
                     Remap2dWork& w, Remap2dReport& report);

}  // namespace ver::hydro2d
