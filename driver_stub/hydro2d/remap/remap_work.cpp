#include "driver_stub/hydro2d/remap/remap_work.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ver::hydro2d {

Remap2dWork::Remap2dWork(const State2d& s, const std::vector<hydro::Material>& materials) {
  const RzMesh& m = s.mesh;
  const auto cells = static_cast<std::size_t>(m.cells());
  const auto faces = static_cast<std::size_t>(std::max((m.nr + 1) * m.nz, m.nr * (m.nz + 1)));
  dv_r.assign(static_cast<std::size_t>((m.nr + 1) * m.nz), 0.0);
  dv_z.assign(static_cast<std::size_t>(m.nr * (m.nz + 1)), 0.0);
  v_cur.assign(cells, 0.0);
  face_mass.assign(faces, 0.0);
  for (auto* a : {&node_mass, &pr, &pz, &node_ke})
    a->assign(static_cast<std::size_t>(m.nodes()), 0.0);
  const auto longest = static_cast<std::size_t>(std::max(m.nr, m.nz) + 1);
  for (auto* a : {&line_phi, &line_ur, &line_uz}) a->assign(longest, 0.0);
  line_first.assign(longest, 0);
  mats.resize(materials.size());
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const auto nx = static_cast<std::size_t>(materials[k].nxv());
    MaterialSums& w = mats[k];
    w.face_vol.assign(faces, 0.0);
    for (auto* a : {&w.vol, &w.mass, &w.e}) a->assign(cells, 0.0);
    w.s.assign(6 * cells, 0.0);
    w.xv.assign(nx * cells, 0.0);
  }
}

bool face_shift(const RzMesh& mesh, const Axis& axis, int line, int p, double dv, double& w) {
  w = 0.0;
  if (dv == 0.0) return true;
  if (!axis.along_r) {
    w = dv / mesh.face_area_z(line, p);
    return true;
  }
  const double dz = mesh.z[line + 1] - mesh.z[line];
  if (mesh.geometry == Geometry::kPlanar) {
    w = dv / dz;
    return true;
  }
  const double r = mesh.r[p], x = dv / (std::numbers::pi * dz);
  const double root = r * r + x;
  if (!(root >= 0.0)) return false;
  w = x / (r + std::sqrt(root));  // (r + w)^2 = r^2 + x without cancellation
  return std::isfinite(w);
}

}  // namespace ver::hydro2d
