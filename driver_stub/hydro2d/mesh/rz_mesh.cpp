#include "driver_stub/hydro2d/mesh/rz_mesh.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ver::hydro2d {

double RzMesh::cell_volume(int i, int j) const {
  const double dz = z[j + 1] - z[j];
  if (geometry == Geometry::kPlanar) return (r[i + 1] - r[i]) * dz;
  return std::numbers::pi * (r[i + 1] * r[i + 1] - r[i] * r[i]) * dz;
}

double RzMesh::face_area_r(int i, int j) const {
  const double dz = z[j + 1] - z[j];
  return geometry == Geometry::kPlanar ? dz : 2.0 * std::numbers::pi * r[i] * dz;
}

double RzMesh::face_area_z(int i, int /*j*/) const {
  if (geometry == Geometry::kPlanar) return r[i + 1] - r[i];
  return std::numbers::pi * (r[i + 1] * r[i + 1] - r[i] * r[i]);
}

RzMesh make_uniform_mesh(Geometry geometry, double r0, double r1, int nr, double z0, double z1,
                         int nz) {
  if (nr < 1 || nz < 1)
    throw std::invalid_argument(fmt::format("mesh: {} x {} cells (at least 1 x 1)", nr, nz));
  if (!(std::isfinite(r0) && std::isfinite(r1) && r1 > r0))
    throw std::invalid_argument(fmt::format("mesh: r from {} to {} cm is empty", r0, r1));
  if (!(std::isfinite(z0) && std::isfinite(z1) && z1 > z0))
    throw std::invalid_argument(fmt::format("mesh: z from {} to {} cm is empty", z0, z1));
  if (geometry == Geometry::kAxisymmetric && r0 < 0.0)
    throw std::invalid_argument(fmt::format("mesh: r0 = {} cm < 0 in axisymmetric geometry", r0));
  RzMesh mesh;
  mesh.geometry = geometry;
  mesh.nr = nr;
  mesh.nz = nz;
  mesh.r.resize(nr + 1);
  mesh.z.resize(nz + 1);
  for (int i = 0; i <= nr; ++i) mesh.r[i] = r0 + (r1 - r0) * i / nr;
  for (int j = 0; j <= nz; ++j) mesh.z[j] = z0 + (z1 - z0) * j / nz;
  mesh.r[nr] = r1;
  mesh.z[nz] = z1;
  return mesh;
}

}  // namespace ver::hydro2d
