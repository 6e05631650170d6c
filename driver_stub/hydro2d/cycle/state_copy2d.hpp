// The cycle's copies of the state (docs/host2d.md section 6): the snapshot of the cycle's
// start (a repeated step restores it; the tracers move from it), the restore, and the step's
// start copies. The node and material arrays are copied in fixed ranges on the host's threads;
// every other member by assignment (a member added to State2d or MaterialField is copied too).
#pragma once

#include <vector>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro2d/cycle/state2d.hpp"

namespace ver::hydro2d {

/// dst = src. src's arrays are moved aside during the assignment of the rest and are back
/// when this returns (or throws); dst keeps its arrays' storage when the sizes fit.
void copy_state2d(State2d& dst, State2d& src, hydro::BlockPool* pool);

/// dst = src for one array, in fixed ranges on the pool (none: the caller).
void copy_array2d(std::vector<double>& dst, const std::vector<double>& src, hydro::BlockPool* pool);

}  // namespace ver::hydro2d
