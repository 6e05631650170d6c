// Runs a path: the segments in order, each cut into sub-steps. Adaptive sub-steps use step
// doubling: one full step and two half steps from the same state; the two half steps are kept
// when they agree with the full step to the tolerance (on sigma11, theta or both), else the step
// is halved and retried; it is doubled when the agreement is within a quarter of the tolerance.
// A failed step (kernel, EOS, control solve) is also halved and retried. Fixed steps run without
// control. Every accepted step is handed to the row sink (the initial state first).
// Global error control (StepControl::global_tolerance > 0, adaptive steps): the path is run
// first without output, then again on the same grid with single full steps; the difference of
// the two at the segment ends estimates the global error of the fine run (Richardson, first
// order). While it exceeds the global tolerance the step-doubling tolerance is tightened and
// the pilot repeated (at most 5 passes); the run that writes the rows uses the last tolerance.
#pragma once

#include <functional>
#include <limits>
#include <string>

#include "driver_stub/point/path.hpp"
#include "driver_stub/point/state.hpp"
#include "driver_stub/point/step.hpp"
#include "ep_module/material.hpp"

namespace ver::point {

/// One output row: the state after a step and the step's record (nullptr for the initial state).
struct Row {
  long index = 0;   // 0 for the initial state
  int segment = 0;  // 1-based segment number (0 for the initial state)
  const PointState* state = nullptr;
  const StepResult* step = nullptr;
};

using RowSink = std::function<void(const Row&)>;

/// The global error control of an adaptive run (StepControl::global_tolerance).
struct GlobalControl {
  int passes = 0;                // pilot runs (0: control off)
  double estimate = 0.0;         // Richardson estimate of the global relative error
  double local_tolerance = 0.0;  // the step-doubling tolerance the run used
  bool met = true;               // estimate <= global_tolerance
};

struct RunStats {
  long steps = 0;             // accepted steps
  long rejected_error = 0;    // sub-steps rejected by the step-doubling test
  long rejected_failure = 0;  // sub-steps rejected because a step failed
  int max_compaction_iterations = 0;
  int max_heat_iterations = 0;
  int max_strength_iterations = 0;
  int max_energy_iterations = 0;
  int max_control_iterations = 0;
  double dt_min = std::numeric_limits<double>::infinity();  // 10 us
  double dt_max = 0.0;                                      // 10 us
  long eos_unstable_steps = 0;  // steps ending in a state with (dp/drho)_S <= 0
  double min_entropy_production = std::numeric_limits<double>::infinity();
  long negative_entropy_steps = 0;  // steps with entropy production < 0
  GlobalControl global;
};

struct RunResult {
  bool ok = false;
  std::string error;  // names the path file, the segment's line and the failure
  RunStats stats;
  PointState final_state;
};

/// Runs `path` for material `m` from its reference state.
RunResult run_path(const Material& m, const Path& path, const RowSink& sink);

/// Same from a given state with given levels (for tests and restarts).
RunResult run_path_from(const Model& model, const PointState& start, const Path& path,
                        const RowSink& sink);

}  // namespace ver::point
