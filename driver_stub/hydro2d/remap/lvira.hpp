// LVIRA (Puckett 1991), an option of the remap's interface normal (docs/host2d.md, "Remap"):
// starting from Youngs' normal, the angle of the line that, cut through the cell at the
// cell's material volume, gives the 3 x 3 neighbours the volume fractions closest to theirs
// (least squares, r-z volumes); a straight interface is reproduced exactly in both geometries.
#pragma once

#include "driver_stub/hydro2d/remap/youngs.hpp"

namespace ver::hydro2d {

inline constexpr int kLviraMaxIterations = 40;

/// The stencil of a cell for LVIRA: fraction f[b][a] of cell (i - 1 + a, j - 1 + b) and its
/// rectangle [r0[a], r1[a]] x [z0[b], z1[b]] in coordinates from the centre cell's lower
/// corner, whose r is r_origin; used[b][a] false beyond the mesh's edges.
struct Stencil {
  double f[3][3] = {};
  double r0[3] = {}, r1[3] = {}, z0[3] = {}, z1[3] = {};
  bool used[3][3] = {};
  double r_origin = 0.0;
};

/// The refined normal: golden-section search on the angle within 1.2 rad of `start`,
/// tolerance 1e-7 rad, at most kLviraMaxIterations; `iterations` receives the count.
Line lvira_normal(Geometry geometry, const Stencil& st, const Line& start, int& iterations);

}  // namespace ver::hydro2d
