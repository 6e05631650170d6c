// The limits every host (1D and 2D) puts on its CFL step, in this order: nothing moving (no
// finite step: the rest of the interval), at most dt_growth times the previous step, dt_initial
// on the first step, dt_max, and landing on the target time (the step before it at most half
// of what is left, so that no sliver step remains). `reason` names the last limit that bound.
#pragma once

#include <cmath>

namespace ver::hydro {

struct StepLimits {
  double dt_prev = 0.0;     // the previous step (0 before the first cycle), s
  double dt_growth = 1.1;   // largest ratio of two consecutive steps
  double dt_initial = 0.0;  // first step, s (0: none)
  double dt_max = 0.0;      // s
  double left = 0.0;        // time to the target, s
};

template <class Reason>
void limit_step(double& dt, Reason& reason, const StepLimits& l) {
  if (!std::isfinite(dt)) {  // nothing moves: no material, no sound
    dt = l.left;
    reason = "output";
  }
  if (l.dt_prev > 0.0 && dt > l.dt_growth * l.dt_prev) {
    dt = l.dt_growth * l.dt_prev;
    reason = "growth";
  }
  if (l.dt_prev <= 0.0 && l.dt_initial > 0.0 && dt > l.dt_initial) {
    dt = l.dt_initial;
    reason = "dtinit";
  }
  if (dt > l.dt_max) {
    dt = l.dt_max;
    reason = "dtmax";
  }
  if (dt >= l.left) {
    dt = l.left;
    reason = "output";
  } else if (2.0 * dt > l.left) {
    dt = 0.5 * l.left;
  }
}

}  // namespace ver::hydro
