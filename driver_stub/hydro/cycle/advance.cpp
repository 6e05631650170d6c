#include "driver_stub/hydro/cycle/advance.hpp"

#include <fmt/format.h>

#include "driver_stub/hydro/output/tracers.hpp"

namespace ver::hydro {

void advance(Hydro& h, double t_end, State& snapshot,
             const std::function<void(const CycleReport&)>& on_cycle) {
  while (h.state.t < t_end) {
    if (h.state.cycle >= h.deck.control.max_cycles)
      throw CycleError(fmt::format("maxcycles = {} reached at t = {:.6e} s before t = {:.6e} s",
                                   h.deck.control.max_cycles, h.state.t, t_end));
    const CycleReport r = run_cycle(h, t_end, snapshot);
    record_tracers(h, false);
    if (on_cycle) on_cycle(r);
  }
}

}  // namespace ver::hydro
