// How the packages (regions) fill a cell of the fixed mesh, and the void (docs/host2d.md
// section 10, "Void"). A cell is sampled at the centres of kFillSamples x kFillSamples equal
// sub-rectangles, each weighted by its exact volume (2 pi r_mid dr dz in r-z, dr dz in planar
// geometry), and each sample belongs to the last region holding it:
//  - a cell every sample of which is in some region is filled as before void existed: the whole
//    cell belongs to the last region holding its centre (package boundaries inside the mesh
//    stay staircased, no mixed cells between packages from the set-up);
//  - a cell with samples in no region (the void) gives each region the volume of its samples,
//    and the rest of the cell is void (the void fraction 1 - sum of the materials' fractions).
#pragma once

#include <vector>

#include "driver_stub/hydro2d/cycle/setup2d.hpp"

namespace ver::hydro2d {

inline constexpr int kFillSamples = 16;

/// Whether region g holds the point (r, z) (a box's and a disk's edge included).
bool region_holds(const Region2d& g, double r, double z);

/// The fill of the cell [ra, rb] x [za, zb]: share[g] the fraction of the cell's volume given to
/// region g (regions.size() entries), summing to 1 - the returned void fraction.
double cell_fill(Geometry geometry, const std::vector<Region2d>& regions, double ra, double rb,
                 double za, double zb, std::vector<double>& share);

}  // namespace ver::hydro2d
