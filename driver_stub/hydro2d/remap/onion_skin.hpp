// The interfaces of a mixed cell by onion skin (docs/host2d.md, "Remap"), as
// vtkYoungsMaterialInterface orders them: the components (materials and the void) are taken
// in a fixed order; each one's line is cut, with its own Youngs normal, from what the
// components before it left, and the last one takes the rest. The regions are convex.
#pragma once

#include "driver_stub/hydro2d/remap/youngs.hpp"

namespace ver::hydro2d {

inline constexpr int kMaxComponents = hydro::kMaxMaterials + 1;  // the materials and the void

struct CellInterfaces {
  int count = 0;
  Line line[kMaxComponents];  // component k's side of what 0..k-1 left (unused for the last)
  int iterations = 0;         // the most any cut took
  int failures = 0;           // cuts that did not converge
};

/// Cuts the convex `cell` (r from r_origin) into `count` components: component k gets the
/// volume target[k] (clamped to what is left) on the side of normal[k] (its nr, nz).
CellInterfaces reconstruct(Geometry geometry, const Polygon& cell, double r_origin, int count,
                           const double* target, const Line* normal);

/// The volume of every component within the convex `region` (the same coordinates):
/// out[k] for k < interfaces.count; they add up to the region's volume to round-off.
void region_volumes(Geometry geometry, const Polygon& region, double r_origin,
                    const CellInterfaces& interfaces, double* out);

}  // namespace ver::hydro2d
