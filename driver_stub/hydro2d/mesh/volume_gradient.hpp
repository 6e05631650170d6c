// The volume of a quadrilateral cell and its derivatives with respect to its four node
// positions (docs/host2d.md section 3). The node forces of the compatible Lagrangian step are
// p dV/dx_k, so the work the forces do is the p dV of the cell. Vertices counterclockwise:
// k = 0 (i, j), 1 (i + 1, j), 2 (i + 1, j + 1), 3 (i, j + 1).
//  planar:       A = 1/2 sum (r_k z_{k+1} - r_{k+1} z_k),
//                dA/dr_k = (z_{k+1} - z_{k-1}) / 2, dA/dz_k = (r_{k-1} - r_{k+1}) / 2;
//  axisymmetric: V = 2 pi M, M = 1/6 sum (r_k + r_{k+1}) (r_k z_{k+1} - r_{k+1} z_k),
//                dM/dr_k = [2 r_k (z_{k+1} - z_{k-1}) + r_{k-1} (z_k - z_{k-1})
//                           + r_{k+1} (z_{k+1} - z_k)] / 6,
//                dM/dz_k = [(r_{k-1} + r_k) r_{k-1} - (r_k + r_{k+1}) r_{k+1}] / 6.
#pragma once

#include <array>
#include <numbers>

#include "driver_stub/hydro2d/mesh/rz_geometry.hpp"

namespace ver::hydro2d {

struct QuadGradient {
  double volume = 0.0;               // cm^3 (planar: cm^2 times 1 cm)
  std::array<double, 4> dr{}, dz{};  // dV/dr_k, dV/dz_k, cm^2
};

inline QuadGradient quad_gradient(Geometry geometry, const std::array<double, 4>& r,
                                  const std::array<double, 4>& z) {
  QuadGradient g;
  const std::array<Point, 4> quad{Point{r[0], z[0]}, Point{r[1], z[1]}, Point{r[2], z[2]},
                                  Point{r[3], z[3]}};
  g.volume = volume(geometry, std::span<const Point>(quad));
  for (int k = 0; k < 4; ++k) {
    const int a = (k + 3) % 4, b = (k + 1) % 4;  // previous and next vertex
    if (geometry == Geometry::kPlanar) {
      g.dr[k] = 0.5 * (z[b] - z[a]);
      g.dz[k] = 0.5 * (r[a] - r[b]);
      continue;
    }
    constexpr double kScale = 2.0 * std::numbers::pi / 6.0;
    g.dr[k] = kScale * (2.0 * r[k] * (z[b] - z[a]) + r[a] * (z[k] - z[a]) + r[b] * (z[b] - z[k]));
    g.dz[k] = kScale * ((r[a] + r[k]) * r[a] - (r[k] + r[b]) * r[b]);
  }
  return g;
}

/// The node numbers of cell (i, j)'s corners, counterclockwise.
inline std::array<int, 4> quad_nodes(int nr, int i, int j) {
  const int n0 = j * (nr + 1) + i, n3 = n0 + nr + 1;
  return {n0, n0 + 1, n3 + 1, n3};
}

/// The corner positions of cell (i, j) from node arrays, counterclockwise.
inline void gather_quad(int nr, int i, int j, const double* node_r, const double* node_z,
                        std::array<double, 4>& r, std::array<double, 4>& z) {
  const std::array<int, 4> nodes = quad_nodes(nr, i, j);
  for (int k = 0; k < 4; ++k) {
    r[k] = node_r[nodes[k]];
    z[k] = node_z[nodes[k]];
  }
}

}  // namespace ver::hydro2d
