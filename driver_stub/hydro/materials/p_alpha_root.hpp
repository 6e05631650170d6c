// A bracketed, safeguarded Newton iteration for an increasing function on [lo, hi]
// (f(lo) <= 0 <= f(hi)): Newton from x0 (clamped into the bracket; started at the upper end a
// convex function converges monotonically), bisection whenever the step leaves the bracket or
// the derivative is not positive; the bracket shrinks by the sign of every residual. Stops when
// the Newton step or the bracket is below `tolerance` (absolute in x) or the residual is exactly
// zero; `converged` false after `max_iterations`.
#pragma once

#include <algorithm>
#include <cmath>

namespace ver::hydro {

struct RootResult {
  double x = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// fn(x, f, df) evaluates the function and its derivative at x.
template <class Fn>
RootResult bracketed_newton(Fn fn, double lo, double hi, double x0, double tolerance,
                            int max_iterations) {
  RootResult r;
  double x = std::clamp(x0, lo, hi);
  for (int it = 1; it <= max_iterations; ++it) {
    double f = 0.0, df = 0.0;
    fn(x, f, df);
    r.iterations = it;
    if (f == 0.0) {
      r.x = x;
      r.converged = true;
      return r;
    }
    (f > 0.0 ? hi : lo) = x;
    if (df > 0.0 && std::abs(f / df) <= tolerance) {  // the Newton step is below the tolerance
      r.x = std::clamp(x - f / df, lo, hi);
      r.converged = true;
      return r;
    }
    double next = df > 0.0 ? x - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: stay in the bracket
    x = next;
    if (hi - lo <= tolerance) {
      r.x = x;
      r.converged = true;
      return r;
    }
  }
  r.x = x;
  return r;
}

}  // namespace ver::hydro
