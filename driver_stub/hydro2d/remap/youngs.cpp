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
  if (region.n > 0) {
    cut.line.ar = region.v[0].r;
    cut.line.az = region.v[0].z;
  }
  // the extreme vertices, compared by n.(p_k - p_best): differences of nearby coordinates keep
  // the order of two vertices whose n.p differ far below the rounding of n.p itself
  int k_lo = 0, k_hi = 0;
  auto along = [&](int k, int from) {
    return nr * (region.v[k].r - region.v[from].r) + nz * (region.v[k].z - region.v[from].z);
  };
  for (int k = 1; k < region.n; ++k) {
    if (along(k, k_lo) < 0.0) k_lo = k;
    if (along(k, k_hi) > 0.0) k_hi = k;
  }
  const double lo = region.n > 0 ? along(k_lo, 0) : 0.0;
  const double hi = region.n > 0 ? along(k_hi, 0) : 0.0;
  const double total = polygon_volume(geometry, region, r_origin);
  // a part below 1e-15 of the region is round-off: the empty (or the full) side
  if (region.n < 3 || !(total > 0.0) || !(target > kCutNegligible * total)) {
    cut.line.d = lo;
    cut.converged = true;
    return cut;
  }
  if (target >= (1.0 - kCutNegligible) * total) {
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
  Side side{geometry, &local, r_origin + ref.r, Line{nr, nz, 0.0, 0.0, 0.0}, below};
  const double dir = below ? 1.0 : -1.0;  // t grows into the region
  auto g = [&](double t) { return side(dir * t) - want; };
  // Brent's method on [a, b] = [0, span]: g(0) = -want < 0, g(span) = total - want > 0
  double a = 0.0, b = region.n > 0 ? along(k_hi, k_lo) : 0.0, fa = -want, fb = total - want;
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
