// The end of a step's check of the state (cycle2d.cpp): no NaN or infinity in a present
// material's density, energy, pressure or temperature, nor in a node velocity.
#pragma once

#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

/// The first non-finite value of the state, the one a serial scan finds (the cells material by
/// material in cell order, then the nodes), on the threads' row chunks: each chunk finds its
/// first, and the chunks' are compared by material, then in chunk order.
Failure2d check_state2d(Host2d& h);

}  // namespace ver::hydro2d
