// 1D interface tracking of the remap: the volume swept through a face comes from the side of
// its donor cell next to that face; the donor's materials (and void) are stacked in the order
// of their volume-fraction gradient f_m(j+1) - f_m(j-1) (the material more present on the
// right lies on the right), and the flux takes the materials at that end first.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// From h.delta (the Lagrangian displacement of every face) fills each material's
/// scratch.face_vol (signed flux volume per face, rightward positive; the faces 0 and N also
/// carry what an exterior donor brings in: the inflow material, the boundary cell's mixture for
/// a transmissive side, nothing (void) for a free side).
void partition_fluxes(Hydro& h);

}  // namespace ver::hydro
