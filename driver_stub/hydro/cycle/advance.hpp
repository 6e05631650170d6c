// Running cycles up to a time (the core loop without output; `ver run` adds edits, tracers,
// progress and restart dumps around it).
#pragma once

#include <functional>

#include "driver_stub/hydro/cycle/cycle.hpp"

namespace ver::hydro {

/// Cycles until state.t == t_end (landing exactly) or max_cycles; calls on_cycle after each.
/// Throws CycleError.
void advance(Hydro& h, double t_end, State& snapshot,
             const std::function<void(const CycleReport&)>& on_cycle = {});

}  // namespace ver::hydro
