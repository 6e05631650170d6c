// One cycle of the host: time step, kick, Lagrangian move, constitutive update (EP hook),
// energy, (Eulerian: remap), thermodynamics (VERSWP -> EOSVEV -> VERSTO). A cycle that fails
// anywhere is repeated from its saved start with a step 4 times smaller, up to `retries` times.
#pragma once

#include <stdexcept>

#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro/cycle/timestep.hpp"

namespace ver::hydro {

/// A cycle that failed at the smallest step: the message names the cycle, time, cell,
/// material and reason. The state is the one at the start of that cycle.
class CycleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CycleReport {
  TimeStep step;  // as chosen (dt is the step actually taken)
  int attempts = 1;
};

/// Advances by one cycle, not beyond t_target. `snapshot` is work space (the cycle's start).
CycleReport run_cycle(Hydro& h, double t_target, State& snapshot);

}  // namespace ver::hydro
