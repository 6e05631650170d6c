// Bracketed root finding (Brent's method): tolerance, iteration cap, never leaves the bracket.
#pragma once

#include <cmath>
#include <limits>
#include <utility>

namespace ver {

struct RootResult {
  double x = 0.0;
  double f = 0.0;
  int iterations = 0;
  bool converged = false;
};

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
