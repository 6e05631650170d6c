// The volumes the fixed faces sweep between their fixed and their moved positions (the
// contract of cycle/state2d.hpp): r face (i, j) from node (i, j) to (i, j + 1), positive when
// it moves towards +r; z face (i, j) from node (i, j) to (i + 1, j), positive towards +z. The
// moved cell's volume is the fixed one plus dv_r(i + 1, j) - dv_r(i, j) + dv_z(i, j + 1) -
// dv_z(i, j) (the edge sums cancel).
#pragma once

#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// Fills w.dv_r, w.dv_z and w.v_cur (the moved cells' volumes by the identity above), on the
/// pool's threads by rows when there is one (each value from its own nodes).
void swept_volumes(const State2d& s, Remap2dWork& w, hydro::BlockPool* pool = nullptr);

/// The volume of the moved quadrilateral of cell (i, j).
double moved_cell_volume(const State2d& s, int i, int j);

}  // namespace ver::hydro2d
