#include "driver_stub/hydro2d/remap/youngs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ver::hydro2d {

Line youngs_normal(const double f[3][3], const double rc[3], const double zc[3]) {
  double gr = 0.0, gz = 0.0;
  for (int b = 0; b < 2; ++b)  // the corner between rows b, b+1 and columns a, a+1
    for (int a = 0; a < 2; ++a) {
      gr += 0.5 * (f[b][a + 1] + f[b + 1][a + 1] - f[b][a] - f[b + 1][a]) / (rc[a + 1] - rc[a]);
      gz += 0.5 * (f[b + 1][a] + f[b + 1][a + 1] - f[b][a] - f[b][a + 1]) / (zc[b + 1] - zc[b]);
    }
  const double norm = std::hypot(gr, gz);
  if (!(norm > 0.0)) return {1.0, 0.0, 0.0};
  return {-gr / norm, -gz / norm, 0.0};
}

namespace {

/// The volume on the side of the line n.p = d (local coordinates) that `below` selects.
struct Side {
  Geometry geometry;
  const Polygon* region;
  double r_origin;
  Line line;
  bool below;
  double operator()(double d) {
    line.d = d;
    return polygon_volume(geometry, clip(*region, line, below), r_origin);
  }
};

}  // namespace

Cut cut_region(Geometry geometry, const Polygon& region, double r_origin, double nr, double nz,
               double target) {
  Cut cut;
  cut.line = {nr, nz, 0.0};
  int k_lo = 0, k_hi = 0;
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < region.n; ++k) {
    const double s = nr * region.v[k].r + nz * region.v[k].z;
    if (k == 0 || s < lo) {
      lo = s;
      k_lo = k;
    }
    if (k == 0 || s > hi) {
      hi = s;
      k_hi = k;
    }
  }
  const double total = polygon_volume(geometry, region, r_origin);
  if (region.n < 3 || !(total > 0.0) || !(target > 0.0)) {
    cut.line.d = lo;
    cut.converged = true;
    return cut;
  }
  if (target >= total) {
    cut.line.d = hi;
    cut.volume = total;
    cut.converged = true;
    return cut;
  }
  // the smaller side: below the line from the lowest vertex, or above it from the highest,
  // in coordinates from that vertex (where the line constant is 0)
  const bool below = target <= 0.5 * total;
  const double want = below ? target : total - target;
  const Point ref = region.v[below ? k_lo : k_hi];
  const Polygon local = shifted(region, ref.r, ref.z);
  Side side{geometry, &local, r_origin + ref.r, cut.line, below};
  const double dir = below ? 1.0 : -1.0;  // t grows into the region
  auto g = [&](double t) { return side(dir * t) - want; };
  // Brent's method on [a, b] = [0, span]: g(0) = -want < 0, g(span) = total - want > 0
  double a = 0.0, b = hi - lo, fa = -want, fb = total - want;
  double c = a, fc = fa, d = b - a, e = d;
  const double vtol = 1e-14 * want;
  for (cut.iterations = 1; cut.iterations <= kCutMaxIterations; ++cut.iterations) {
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
    const double ttol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 1e-300;
    const double m = 0.5 * (c - b);
    if (std::abs(fb) <= vtol || std::abs(m) <= ttol) {
      cut.converged = true;
      break;
    }
    if (std::abs(e) >= ttol && std::abs(fa) > std::abs(fb)) {  // interpolation
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * m * q - std::abs(ttol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {  // bisection
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > ttol ? d : (m > 0.0 ? ttol : -ttol);
    fb = g(b);
  }
  cut.iterations = std::min(cut.iterations, kCutMaxIterations);
  cut.line.d = dir * b;
  cut.line.ar = ref.r;
  cut.line.az = ref.z;
  cut.volume = below ? fb + want : total - (fb + want);
  return cut;
}

}  // namespace ver::hydro2d
