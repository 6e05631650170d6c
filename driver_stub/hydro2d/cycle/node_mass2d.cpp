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

void node_masses(const State2d& s, std::vector<double>& mass) {
  const RzMesh& mesh = s.mesh;
  mass.assign(static_cast<std::size_t>(mesh.nodes()), 0.0);
  for (int j = 0; j < mesh.nz; ++j)
    for (int i = 0; i < mesh.nr; ++i) {
      const int c = mesh.cell(i, j);
      double m = 0.0;
      for (const auto& f : s.mats) m += f.mass[c];
      const std::array<int, 4> nodes = quad_nodes(mesh.nr, i, j);
      for (int k = 0; k < 4; ++k) mass[nodes[k]] += m * corner_weight(mesh, i, k);
    }
}

}  // namespace ver::hydro2d
