#include "driver_stub/hydro2d/remap/lvira.hpp"

#include <cmath>

namespace ver::hydro2d {

namespace {

/// The squared misfit of the neighbours' fractions for the line of angle `angle` through the
/// centre cell at its volume.
double misfit(Geometry g, const Stencil& st, double angle) {
  const double nr = std::cos(angle), nz = std::sin(angle);
  const Polygon centre = rectangle(st.r0[1], st.r1[1], st.z0[1], st.z1[1]);
  const double v = polygon_volume(g, centre, st.r_origin);
  const Cut cut = cut_region(g, centre, st.r_origin, nr, nz, st.f[1][1] * v);
  double sum = 0.0;
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      if (!st.used[b][a] || (a == 1 && b == 1)) continue;
      const Polygon cell = rectangle(st.r0[a], st.r1[a], st.z0[b], st.z1[b]);
      const double vc = polygon_volume(g, cell, st.r_origin);
      const double fc = polygon_volume(g, clip(cell, cut.line, true), st.r_origin) / vc;
      sum += (fc - st.f[b][a]) * (fc - st.f[b][a]);
    }
  return sum;
}

}  // namespace

Line lvira_normal(Geometry geometry, const Stencil& st, const Line& start, int& iterations) {
  const double theta = std::atan2(start.nz, start.nr);
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = theta - 1.2, hi = theta + 1.2;
  double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  double f1 = misfit(geometry, st, x1), f2 = misfit(geometry, st, x2);
  for (iterations = 0; iterations < kLviraMaxIterations && hi - lo > 1e-7; ++iterations) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - golden * (hi - lo);
      f1 = misfit(geometry, st, x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + golden * (hi - lo);
      f2 = misfit(geometry, st, x2);
    }
  }
  // the start if the search found nothing better (a flat or noisy neighbourhood)
  const double best = f1 <= f2 ? x1 : x2;
  if (std::min(f1, f2) > misfit(geometry, st, theta)) return start;
  return {std::cos(best), std::sin(best), 0.0};
}

}  // namespace ver::hydro2d
