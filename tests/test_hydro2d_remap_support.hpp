// Prescribed motions for the 2D remap's tests, built directly as State2d (no Lagrangian step):
// the nodes move by u dt, every material keeps its volume fraction of the moved cell and its
// mass (the Lagrangian state of a uniform motion), and shapes are convex polygons whose exact
// fraction of each cell comes from clipping the cell by the polygon's edges.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "driver_stub/hydro2d/remap/plic_polygon.hpp"
#include "driver_stub/hydro2d/remap/remap2d.hpp"
#include "driver_stub/hydro2d/remap/swept_volumes.hpp"

namespace ver::hydro2d::testing {

/// A state on a uniform mesh with `nmat` materials (nothing filled), nodes on the fixed mesh.
inline State2d make_state(Geometry g, double r0, double r1, int nr, double z0, double z1, int nz,
                          const std::vector<hydro::Material>& materials) {
  State2d s;
  s.mesh = make_uniform_mesh(g, r0, r1, nr, z0, z1, nz);
  s.r.resize(s.mesh.nodes());
  s.z.resize(s.mesh.nodes());
  s.ur.assign(s.mesh.nodes(), 0.0);
  s.uz.assign(s.mesh.nodes(), 0.0);
  s.q.assign(s.mesh.cells(), 0.0);
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nr; ++i) {
      s.r[s.mesh.node(i, j)] = s.mesh.r[i];
      s.z[s.mesh.node(i, j)] = s.mesh.z[j];
    }
  s.mats.resize(materials.size());
  for (std::size_t k = 0; k < materials.size(); ++k)
    s.mats[k].resize(s.mesh.cells(), materials[k].nxv());
  return s;
}

/// A convex polygon (counterclockwise) approximating a disk with 256 sides.
inline std::vector<Point> disk(double rc, double zc, double radius) {
  std::vector<Point> p(256);
  for (int k = 0; k < 256; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 256;
    p[k] = {rc + radius * std::cos(a), zc + radius * std::sin(a)};
  }
  return p;
}

/// The exact volume fraction of cell (i, j) inside the convex polygon moved by (dr, dz).
inline double shape_fraction(const RzMesh& m, int i, int j, const std::vector<Point>& shape,
                             double dr, double dz) {
  const double r0 = m.r[i], z0 = m.z[j];
  Polygon cell = rectangle(0.0, m.r[i + 1] - r0, 0.0, m.z[j + 1] - z0);
  const auto n = shape.size();
  for (std::size_t k = 0; k < n && cell.n > 0; ++k) {
    const Point a{shape[k].r + dr - r0, shape[k].z + dz - z0};
    const Point b{shape[(k + 1) % n].r + dr - r0, shape[(k + 1) % n].z + dz - z0};
    const double er = b.r - a.r, ez = b.z - a.z;
    const Line outside{ez, -er, 0.0, a.r, a.z};  // the right of a -> b is outside
    cell = clip(cell, outside, true);
  }
  return polygon_volume(m.geometry, cell, r0) / m.cell_volume(i, j);
}

/// Fills material `k` (density rho, energy e) into the given fraction field and material
/// `background` into the rest (density rho_b).
inline void fill_two(State2d& s, const std::vector<double>& f, double rho, double rho_b) {
  for (int c = 0; c < s.mesh.cells(); ++c) {
    const int i = c % s.mesh.nr, j = c / s.mesh.nr;
    const double v = s.mesh.cell_volume(i, j);
    const double vols[2] = {f[c] * v, (1.0 - f[c]) * v};
    const double rhos[2] = {rho, rho_b};
    for (int k = 0; k < 2; ++k) {
      auto& m = s.mats[k];
      m.vol[c] = vols[k];
      m.rho[c] = vols[k] > 0.0 ? rhos[k] : 0.0;
      m.mass[c] = m.rho[c] * vols[k];
      m.e[c] = vols[k] > 0.0 ? 1e9 * (k + 1) : 0.0;
    }
  }
}

/// The prescribed Lagrangian step of a uniform motion: nodes at fixed + u dt, each material's
/// volume its fraction of the moved cell, mass kept, density the ratio.
inline void move_uniformly(State2d& s, double ur, double uz, double dt) {
  const RzMesh& m = s.mesh;
  for (int j = 0; j <= m.nz; ++j)
    for (int i = 0; i <= m.nr; ++i) {
      const int n = m.node(i, j);
      s.r[n] = m.r[i] + ur * dt;
      s.z[n] = m.z[j] + uz * dt;
      s.ur[n] = ur;
      s.uz[n] = uz;
    }
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const int c = m.cell(i, j);
      const double ratio = moved_cell_volume(s, i, j) / m.cell_volume(i, j);
      for (auto& f : s.mats) {
        if (!(f.vol[c] > 0.0)) continue;
        f.vol[c] *= ratio;
        f.rho[c] = f.mass[c] / f.vol[c];
      }
    }
}

/// Sum over the cells of a material's field.
inline double total(const std::vector<double>& a) {
  double sum = 0.0;
  for (double x : a) sum += x;
  return sum;
}

}  // namespace ver::hydro2d::testing
