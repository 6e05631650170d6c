#include "driver_stub/hydro2d/remap/plic_polygon.hpp"

#include <cmath>

namespace ver::hydro2d {

Polygon rectangle(double r0, double r1, double z0, double z1) {
  Polygon p;
  p.n = 4;
  p.v[0] = {r0, z0};
  p.v[1] = {r1, z0};
  p.v[2] = {r1, z1};
  p.v[3] = {r0, z1};
  return p;
}

Polygon clip(const Polygon& p, const Line& line, bool below) {
  Polygon out;
  if (p.n == 0) return out;
  const double sign = below ? 1.0 : -1.0;
  // signed distance (times |n|) of a vertex beyond the line: <= 0 is kept
  auto beyond = [&](const Point& a) {
    return sign * (line.nr * (a.r - line.ar) + line.nz * (a.z - line.az) - line.d);
  };
  for (int k = 0; k < p.n; ++k) {
    const Point& a = p.v[k];
    const Point& b = p.v[(k + 1) % p.n];
    const double ga = beyond(a), gb = beyond(b);
    if (ga <= 0.0) out.v[out.n++] = a;
    if ((ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0)) {
      // from the end nearer the line, so that a sliver's vertex keeps its precision
      if (std::abs(ga) <= std::abs(gb)) {
        const double t = ga / (ga - gb);
        out.v[out.n++] = {a.r + t * (b.r - a.r), a.z + t * (b.z - a.z)};
      } else {
        const double t = gb / (gb - ga);
        out.v[out.n++] = {b.r + t * (a.r - b.r), b.z + t * (a.z - b.z)};
      }
    }
  }
  if (out.n < 3) out.n = 0;
  return out;
}

double polygon_volume(Geometry geometry, const Polygon& p, double r_origin) {
  if (p.n < 3) return 0.0;
  const Point ref = p.v[0];
  double area = 0.0, moment = 0.0;
  for (int k = 1; k + 1 < p.n; ++k) {  // edges from the first vertex vanish in local coordinates
    const double ar = p.v[k].r - ref.r, az = p.v[k].z - ref.z;
    const double br = p.v[k + 1].r - ref.r, bz = p.v[k + 1].z - ref.z;
    const double cross = ar * bz - br * az;
    area += cross;
    moment += (ar + br) * cross;
  }
  area *= 0.5;
  moment /= 6.0;
  return volume(geometry, AreaMoment{area, moment + (r_origin + ref.r) * area});
}

Polygon shifted(const Polygon& p, double dr, double dz) {
  Polygon out = p;
  for (int k = 0; k < p.n; ++k) out.v[k] = {p.v[k].r - dr, p.v[k].z - dz};
  return out;
}

}  // namespace ver::hydro2d
