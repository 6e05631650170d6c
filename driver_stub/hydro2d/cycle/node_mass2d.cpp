#include "driver_stub/hydro2d/cycle/node_mass2d.hpp"

#include <algorithm>

#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"

namespace ver::hydro2d {

double corner_weight(const RzMesh& mesh, int i, int k) {
  if (mesh.geometry == Geometry::kPlanar) return 0.25;
  const double ra = mesh.r[i], rb = mesh.r[i + 1];
  const bool left = k == 0 || k == 3;
  const double rn = left ? ra : rb, ro = left ? rb : ra;
  return (2.0 * rn + ro) / (6.0 * (ra + rb));
}

void node_mass_rows(const State2d& s, int j0, int j1, double* mass) {
  const RzMesh& mesh = s.mesh;
  // the cells (i - 1, j - 1), (i, j - 1), (i - 1, j), (i, j) in cell order and the node's
  // corner in each: the sum of a scatter over the cells in cell order, bit for bit
  static constexpr int kDi[4] = {-1, 0, -1, 0}, kDj[4] = {-1, -1, 0, 0};
  static constexpr int kCorner[4] = {2, 3, 1, 0};
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i <= mesh.nr; ++i) {
      double sum = 0.0;
      for (int q = 0; q < 4; ++q) {
        const int ci = i + kDi[q], cj = j + kDj[q];
        if (ci < 0 || ci >= mesh.nr || cj < 0 || cj >= mesh.nz) continue;
        const int c = mesh.cell(ci, cj);
        double m = 0.0;
        for (const auto& f : s.mats) m += f.mass[c];
        sum += m * corner_weight(mesh, ci, kCorner[q]);
      }
      mass[mesh.node(i, j)] = sum;
    }
}

void node_masses(const State2d& s, std::vector<double>& mass) {
  mass.assign(static_cast<std::size_t>(s.mesh.nodes()), 0.0);
  node_mass_rows(s, 0, s.mesh.nz + 1, mass.data());
}

}  // namespace ver::hydro2d
