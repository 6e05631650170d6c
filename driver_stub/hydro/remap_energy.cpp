#include "driver_stub/hydro/remap_energy.hpp"

namespace ver::hydro {

namespace {

double cell_mass(const State& s, int j) {
  double m = 0.0;
  for (const auto& f : s.mats) m += f.mass[j];
  return m;
}

}  // namespace

void return_kinetic_energy(Hydro& h) {
  State& s = h.state;
  const int n = s.cells;
  std::vector<double>& loss = h.node_ke;       // per node: KE before (+ in - out) -> the loss
  const std::vector<double>& M = h.node_mass;  // the new node masses (finish_momentum)
  const bool debar = h.deck.control.debar;
  for (int i = 0; i <= n; ++i) {
    loss[i] -= 0.5 * M[i] * s.u[i] * s.u[i];
    s.balance.remap_ke_loss += loss[i];
    if (!(M[i] > 0.0)) {  // nowhere to put it
      if (debar) s.balance.energy_removed += loss[i];
      loss[i] = 0.0;
    }
  }
  if (!debar) return;
  for (int j = 0; j < n; ++j) {
    const double m = cell_mass(s, j);
    if (!(m > 0.0)) continue;
    // the cell's half of each of its two nodes' mass: its share of their losses
    const double heat = 0.5 * m * (loss[j] / M[j] + loss[j + 1] / M[j + 1]);
    if (heat == 0.0) continue;
    const double de = heat / m;
    for (auto& f : s.mats)
      if (f.mass[j] > 0.0) f.e[j] += de;
    s.balance.remap_ke_returned += heat;
  }
}

}  // namespace ver::hydro
