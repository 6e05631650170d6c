#include "driver_stub/hydro2d/remap/swept_volumes.hpp"

#include "driver_stub/hydro2d/remap/plic_polygon.hpp"

namespace ver::hydro2d {

namespace {

/// The quadrilateral a, b, c, d in coordinates from a's fixed node (r0, z0).
double quad_volume(Geometry g, double r0, double z0, Point a, Point b, Point c, Point d) {
  Polygon p;
  p.n = 4;
  p.v[0] = {a.r - r0, a.z - z0};
  p.v[1] = {b.r - r0, b.z - z0};
  p.v[2] = {c.r - r0, c.z - z0};
  p.v[3] = {d.r - r0, d.z - z0};
  return polygon_volume(g, p, r0);
}

}  // namespace

double moved_cell_volume(const State2d& s, int i, int j) {
  const RzMesh& m = s.mesh;
  auto at = [&](int a, int b) {
    const int n = m.node(a, b);
    return Point{s.r[n], s.z[n]};
  };
  return quad_volume(m.geometry, m.r[i], m.z[j], at(i, j), at(i + 1, j), at(i + 1, j + 1),
                     at(i, j + 1));
}

void swept_volumes(const State2d& s, Remap2dWork& w, hydro::BlockPool* pool) {
  const RzMesh& m = s.mesh;
  auto moved = [&](int a, int b) {
    const int n = m.node(a, b);
    return Point{s.r[n], s.z[n]};
  };
  // every face and cell from its own nodes: the rows run on the pool
  for_rows(pool, m.nz, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i <= m.nr; ++i)
        w.dv_r[j * (m.nr + 1) + i] =
            quad_volume(m.geometry, m.r[i], m.z[j], Point{m.r[i], m.z[j]}, moved(i, j),
                        moved(i, j + 1), Point{m.r[i], m.z[j + 1]});
  });
  for_rows(pool, m.nz + 1, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < m.nr; ++i)
        w.dv_z[j * m.nr + i] = quad_volume(m.geometry, m.r[i], m.z[j], Point{m.r[i], m.z[j]},
                                           Point{m.r[i + 1], m.z[j]}, moved(i + 1, j), moved(i, j));
  });
  for_rows(pool, m.nz, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < m.nr; ++i)
        w.v_cur[m.cell(i, j)] = m.cell_volume(i, j) + w.dv_r[j * (m.nr + 1) + i + 1] -
                                w.dv_r[j * (m.nr + 1) + i] + w.dv_z[(j + 1) * m.nr + i] -
                                w.dv_z[j * m.nr + i];
  });
}

}  // namespace ver::hydro2d
