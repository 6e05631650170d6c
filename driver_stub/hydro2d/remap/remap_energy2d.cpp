#include "driver_stub/hydro2d/remap/remap_energy2d.hpp"

#include <algorithm>

#include "driver_stub/hydro2d/remap/remap_momentum2d.hpp"

namespace ver::hydro2d {

double return_kinetic_energy(State2d& s, Remap2dWork& w, bool debar) {
  const RzMesh& m = s.mesh;
  if (m.geometry == Geometry::kAxisymmetric && m.r[0] == 0.0)
    for (int j = 0; j <= m.nz; ++j) s.ur[m.node(0, j)] = 0.0;
  std::vector<double>& loss = w.node_ke;  // before (+ in - out) -> the loss
  const std::vector<double>& M = w.node_mass;
  double most_negative = 0.0;
  for (int n = 0; n < m.nodes(); ++n) {
    loss[n] -= 0.5 * M[n] * (s.ur[n] * s.ur[n] + s.uz[n] * s.uz[n]);
    s.balance.remap_ke_loss += loss[n];
    most_negative = std::min(most_negative, loss[n]);
    if (!(M[n] > 0.0)) {  // nowhere to put it
      if (debar) s.balance.energy_removed += loss[n];
      loss[n] = 0.0;
    }
  }
  if (!debar) return most_negative;
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const int c = m.cell(i, j);
      double cm = 0.0;
      for (const auto& f : s.mats) cm += f.mass[c];
      if (!(cm > 0.0)) continue;
      // the cell's share of each of its nodes' mass: its share of their losses
      const double left = corner_share(m, i, false), right = corner_share(m, i, true);
      const double heat = cm * (left * (loss[m.node(i, j)] / M[m.node(i, j)] +
                                        loss[m.node(i, j + 1)] / M[m.node(i, j + 1)]) +
                                right * (loss[m.node(i + 1, j)] / M[m.node(i + 1, j)] +
                                         loss[m.node(i + 1, j + 1)] / M[m.node(i + 1, j + 1)]));
      if (heat == 0.0) continue;
      for (auto& f : s.mats)
        if (f.mass[c] > 0.0) f.e[c] += heat / cm;
      s.balance.remap_ke_returned += heat;
    }
  return most_negative;
}

}  // namespace ver::hydro2d
