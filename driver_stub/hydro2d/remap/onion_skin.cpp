#include "driver_stub/hydro2d/remap/onion_skin.hpp"

#include <algorithm>

namespace ver::hydro2d {

CellInterfaces reconstruct(Geometry geometry, const Polygon& cell, double r_origin, int count,
                           const double* target, const Line* normal) {
  CellInterfaces out;
  out.count = count;
  Polygon rest = cell;
  for (int k = 0; k + 1 < count; ++k) {
    const Cut cut = cut_region(geometry, rest, r_origin, normal[k].nr, normal[k].nz, target[k]);
    out.line[k] = cut.line;
    out.iterations = std::max(out.iterations, cut.iterations);
    if (!cut.converged) ++out.failures;
    rest = clip(rest, cut.line, false);
  }
  return out;
}

void region_volumes(Geometry geometry, const Polygon& region, double r_origin,
                    const CellInterfaces& interfaces, double* out) {
  Polygon rest = region;
  const int last = interfaces.count - 1;
  for (int k = 0; k < last; ++k) {
    out[k] = polygon_volume(geometry, clip(rest, interfaces.line[k], true), r_origin);
    rest = clip(rest, interfaces.line[k], false);
  }
  if (last >= 0) out[last] = polygon_volume(geometry, rest, r_origin);
}

}  // namespace ver::hydro2d
