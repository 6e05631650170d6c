// Plane geometry of the 2D host: polygons in the (r, z) half plane (or the (x, y) plane) and
// their volumes. In axisymmetric geometry a polygon of area A whose centroid lies at radius
// r_c sweeps the volume 2 pi r_c A about the axis (Pappus); in planar geometry the volume is
// the area times a depth of 1 cm. Both follow from two exact sums over the polygon's edges,
// so the volume of a cell, of a flux region and of a material's part of a cell are computed
// by one formula and add up to round-off.
#pragma once

#include <cmath>
#include <numbers>
#include <span>

namespace ver::hydro2d {

enum class Geometry { kPlanar, kAxisymmetric };

/// The length of the vector (a, b): sqrt(a^2 + b^2), without std::hypot's guard against
/// overflow and underflow (glibc's hypot costs about 12 % of a 2D Lagrangian run); the host's
/// lengths (cm) and velocities (cm/s) lie far inside (1e-150, 1e150).
inline double norm2d(double a, double b) {
  return std::sqrt(a * a + b * b);
}

/// A point of the (r, z) half plane (planar: (x, y)), cm.
struct Point {
  double r = 0.0;
  double z = 0.0;
};

/// Area (cm^2) and first moment about the axis, integral of r dA (cm^3), of a simple polygon
/// whose vertices are listed counterclockwise (clockwise gives both with a minus sign).
struct AreaMoment {
  double area = 0.0;
  double r_moment = 0.0;
};

inline AreaMoment area_moment(std::span<const Point> polygon) {
  AreaMoment sum;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = polygon[k];
    const Point& b = polygon[(k + 1) % n];
    const double cross = a.r * b.z - b.r * a.z;  // twice the signed area of (0, a, b)
    sum.area += cross;
    sum.r_moment += (a.r + b.r) * cross;
  }
  sum.area *= 0.5;
  sum.r_moment /= 6.0;
  return sum;
}

/// Volume (cm^3) of a polygon: swept about the axis (2 pi integral of r dA) or times 1 cm of
/// depth.
inline double volume(Geometry geometry, const AreaMoment& m) {
  return geometry == Geometry::kAxisymmetric ? 2.0 * std::numbers::pi * m.r_moment : m.area;
}

inline double volume(Geometry geometry, std::span<const Point> polygon) {
  return volume(geometry, area_moment(polygon));
}

}  // namespace ver::hydro2d
