#include "driver_stub/hydro2d/remap/remap_work.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ver::hydro2d {

Remap2dWork::Remap2dWork(const State2d& s, const std::vector<hydro::Material>& materials) {
  prepare(s, materials);
}

namespace {

/// a sized n (zeroed when it had another size; left as it is otherwise)
template <class T>
void fit(std::vector<T>& a, std::size_t n) {
  if (a.size() != n) a.assign(n, T{});
}

}  // namespace

void Remap2dWork::prepare(const State2d& s, const std::vector<hydro::Material>& materials) {
  const RzMesh& m = s.mesh;
  const auto cells = static_cast<std::size_t>(m.cells());
  const auto faces = static_cast<std::size_t>(std::max((m.nr + 1) * m.nz, m.nr * (m.nz + 1)));
  fit(dv_r, static_cast<std::size_t>((m.nr + 1) * m.nz));
  fit(dv_z, static_cast<std::size_t>(m.nr * (m.nz + 1)));
  fit(v_cur, cells);
  fit(face_mass, faces);
  for (auto* a : {&node_mass, &pr, &pz, &node_ke}) fit(*a, static_cast<std::size_t>(m.nodes()));
  first_order_faces = 0;
  discards = DiscardSums{};
  mats.resize(materials.size());
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const auto nx = static_cast<std::size_t>(materials[k].nxv());
    MaterialSums& w = mats[k];
    fit(w.face_vol, faces);
    for (auto* a : {&w.vol, &w.mass, &w.e}) fit(*a, cells);
    fit(w.s, 6 * cells);
    fit(w.xv, nx * cells);
  }
}

std::vector<ChunkSums2d>& Remap2dWork::chunk_sums(int n) {
  chunks.assign(static_cast<std::size_t>(n), ChunkSums2d{});
  return chunks;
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
