// One cycle of the 2D host, in the 1D host's order (docs/host2d.md section 3): time step,
// Lagrangian step, (Eulerian mode: the remap, driver_stub/hydro2d/remap), thermodynamics,
// checks. A failing cycle is repeated from its start with dt / 4, up to `retries` times.
#pragma once

#include <stdexcept>

#include "driver_stub/hydro2d/cycle/host2d.hpp"
#include "driver_stub/hydro2d/cycle/timestep2d.hpp"

namespace ver::hydro2d {

/// A cycle failed at its smallest step: the message names cycle, time, cell and reason.
class CycleError2d : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CycleReport2d {
  Step2d step;
  int attempts = 1;
};

/// One cycle towards t_target. Throws CycleError2d.
CycleReport2d run_cycle2d(Host2d& h, double t_target);

/// Cycles until t_end (or throws CycleError2d, also after max_cycles).
void advance2d(Host2d& h, double t_end, long max_cycles = 10000000);

}  // namespace ver::hydro2d
