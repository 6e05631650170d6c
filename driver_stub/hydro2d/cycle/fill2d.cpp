#include "driver_stub/hydro2d/cycle/fill2d.hpp"

#include <algorithm>

namespace ver::hydro2d {

bool region_holds(const Region2d& g, double r, double z) {
  if (g.shape == Shape2d::kDisk) {
    const double dr = r - g.r_c, dz = z - g.z_c;
    return dr * dr + dz * dz <= g.radius * g.radius;
  }
  return r >= g.r_lo && r <= g.r_hi && z >= g.z_lo && z <= g.z_hi;
}

namespace {

int last_holder(const std::vector<Region2d>& regions, double r, double z) {
  int owner = -1;
  for (std::size_t g = 0; g < regions.size(); ++g)
    if (region_holds(regions[g], r, z)) owner = static_cast<int>(g);
  return owner;
}

/// Whether region g holds the whole rectangle (a box or a disk is convex: its four corners).
bool holds_rectangle(const Region2d& g, double ra, double rb, double za, double zb) {
  return region_holds(g, ra, za) && region_holds(g, rb, za) && region_holds(g, ra, zb) &&
         region_holds(g, rb, zb);
}

/// The filled cell's rule: the whole cell to the last region holding its centre (or, with the
/// centre on no region's edge, the largest share).
void fill_by_centre(const std::vector<Region2d>& regions, double ra, double rb, double za,
                    double zb, std::vector<double>& share) {
  int owner = last_holder(regions, 0.5 * (ra + rb), 0.5 * (za + zb));
  if (owner < 0)
    owner = static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
  std::fill(share.begin(), share.end(), 0.0);
  share[static_cast<std::size_t>(owner)] = 1.0;
}

}  // namespace

double cell_fill(Geometry geometry, const std::vector<Region2d>& regions, double ra, double rb,
                 double za, double zb, std::vector<double>& share) {
  share.assign(regions.size(), 0.0);
  // a cell inside one region has every sample held: filled, without sampling
  for (const Region2d& g : regions)
    if (holds_rectangle(g, ra, rb, za, zb)) {
      fill_by_centre(regions, ra, rb, za, zb, share);
      return 0.0;
    }
  const double dr = (rb - ra) / kFillSamples, dz = (zb - za) / kFillSamples;
  double total = 0.0, empty = 0.0;
  for (int a = 0; a < kFillSamples; ++a) {
    const double r = ra + (a + 0.5) * dr;
    // the sub-rectangle's volume over 2 pi dz (r-z) or dz (planar): r dr is exact in r-z
    const double weight = geometry == Geometry::kAxisymmetric ? r * dr : dr;
    for (int b = 0; b < kFillSamples; ++b) {
      const int g = last_holder(regions, r, za + (b + 0.5) * dz);
      total += weight;
      if (g < 0) {
        empty += weight;
      } else {
        share[static_cast<std::size_t>(g)] += weight;
      }
    }
  }
  if (empty == 0.0) {
    fill_by_centre(regions, ra, rb, za, zb, share);
    return 0.0;
  }
  for (double& s : share) s /= total;
  return empty / total;
}

}  // namespace ver::hydro2d
