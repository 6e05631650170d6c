// The library's safeguarded 1-D root finding: one result struct, Brent's method in a bracket, a
// Newton iteration safeguarded by a bracket (bisection when a step leaves it), and the cap of
// every bracket search. Each has a tolerance and an iteration cap and never leaves its bracket.
// (The mock host keeps its own root finders: it may include only the ABI header.)
#pragma once

#include <cmath>
#include <limits>
#include <utility>

namespace ver {

/// Steps of any bracket search (expansion or halving towards a limit) before it reports that no
/// bracket was found: far more than any search in the library takes (a halving search reaches
/// 2^-200 of its start, a growing one 1.6^200).
inline constexpr int kMaxBracketSteps = 200;

struct RootResult {
  double x = 0.0;
  double f = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// Safeguarded Newton for an increasing g on [lo, hi] with g(lo) < 0 <= g(hi), from x0 in it.
/// `g_and_slope(x, slope)` returns g(x) and sets slope = g'(x). A step that leaves the bracket
/// is replaced by bisection; each new value of g narrows the bracket. Converged when a step is
/// at most x_tol (absolute) or g = 0; `x` is the last iterate.
template <class G>
RootResult newton_in_bracket(G&& g_and_slope, double lo, double hi, double x0, double x_tol,
                             int max_iterations) {
  RootResult r;
  double x = x0, slope = 0.0;
  double g = g_and_slope(x, slope);
  if (g == 0.0) return {x, g, 0, true};
  if (x > lo && x < hi) (g > 0.0 ? hi : lo) = x;  // a start inside the bracket narrows it
  for (int it = 1; it <= max_iterations; ++it) {
    r.iterations = it;
    double next = x - g / slope;
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    const double dx = next - x;
    x = next;
    g = g_and_slope(x, slope);
    (g > 0.0 ? hi : lo) = x;
    if (std::abs(dx) <= x_tol || g == 0.0) {
      r.x = x;
      r.f = g;
      r.converged = true;
      return r;
    }
  }
  r.x = x;
  r.f = g;
  return r;
}

/// Root of f in [a, b] with f(a) f(b) <= 0 (fa, fb given); stops when the bracket is narrower
/// than x_tol (absolute) or |f| <= f_tol.
template <class F>
RootResult brent(F&& f, double a, double b, double fa, double fb, double x_tol, double f_tol,
                 int max_iterations) {
  RootResult r;
  if (fa == 0.0) return {a, fa, 0, true};
  if (fb == 0.0) return {b, fb, 0, true};
  if (!(fa * fb < 0.0)) return {a, fa, 0, false};
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 1; it <= max_iterations; ++it) {
    r.iterations = it;
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * x_tol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || std::abs(fb) <= f_tol) {
      r.x = b;
      r.f = fb;
      r.converged = true;
      return r;
    }
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, rr = fb / fc;
        p = s * (2.0 * m * qa * (qa - rr) - (b - a) * (rr - 1.0));
        q = (qa - 1.0) * (rr - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
  }
  r.x = b;
  r.f = fb;
  return r;
}

}  // namespace ver
