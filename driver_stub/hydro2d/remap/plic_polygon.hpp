// Convex polygons of the remap's interface reconstruction (docs/host2d.md, "Remap"): a cell's
// rectangle, the part of it a material's half plane keeps, the strip next to a face. Clipping
// a convex polygon by a half plane gives a convex polygon; volumes are those of
// mesh/rz_geometry.hpp. The remap works in coordinates local to the donor cell (r measured
// from r_origin) and sums the edges relative to the polygon's first vertex, so that a sliver
// far from the axis keeps its relative precision.
#pragma once

#include <array>

#include "driver_stub/hydro/cycle/state.hpp"
#include "driver_stub/hydro2d/mesh/rz_geometry.hpp"

namespace ver::hydro2d {

/// A rectangle cut by one half plane per material and the void: at most 4 + 17 vertices.
inline constexpr int kMaxVertices = 4 + hydro::kMaxMaterials + 1 + 3;

struct Polygon {
  std::array<Point, kMaxVertices> v{};
  int n = 0;
};

/// The half plane nr (r - ar) + nz (z - az) <= d (n points out of the material's side). The
/// anchor (ar, az) is a vertex next to the line, so that d of a sliver keeps its precision.
struct Line {
  double nr = 1.0, nz = 0.0, d = 0.0;
  double ar = 0.0, az = 0.0;
};

/// [r0, r1] x [z0, z1], counterclockwise.
Polygon rectangle(double r0, double r1, double z0, double z1);

/// The part of the convex polygon p on the side n.(p - a) <= d (below = true) or >= d.
Polygon clip(const Polygon& p, const Line& line, bool below);

/// Volume of a counterclockwise polygon whose r coordinates are measured from r_origin
/// (axisymmetric: 2 pi integral of r dA; planar: the area).
double polygon_volume(Geometry geometry, const Polygon& p, double r_origin = 0.0);

/// p moved by (-dr, -dz).
Polygon shifted(const Polygon& p, double dr, double dz);

}  // namespace ver::hydro2d
