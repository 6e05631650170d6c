#include "driver_stub/hydro/remap/remap_energy.hpp"

#include <algorithm>

#include "driver_stub/hydro/cycle/kick.hpp"

namespace ver::hydro {

namespace {

/// Gives `heat` (erg/cm2) to the materials of cell j, of mass m: a gain by mass (the same erg/g
/// each); a loss in proportion to their internal energy, by mass only when none holds any. By
/// mass, a cold trace (e = 0) that the sharing rule let take a mixed cell's expansion paid
/// -p_cell dV / m_cell per gram, which it does not have, at every step length (docs/host.md
/// section 5, "A cold trace"; the 2D host's rule, docs/host2d.md).
void heat_cell(State& s, int j, double heat, double m) {
  double held = 0.0;
  for (const MaterialField& f : s.mats)
    if (f.mass[j] > 0.0) held += std::max(f.mass[j] * f.e[j], 0.0);
  const bool by_energy = heat < 0.0 && held > 0.0;
  for (MaterialField& f : s.mats)
    if (f.mass[j] > 0.0) f.e[j] += by_energy ? heat * std::max(f.e[j], 0.0) / held : heat / m;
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

void lagrangian_stress_power(Hydro& h, double dt) {
  State& s = h.state;
  const bool centred = h.deck.control.energy == EnergyForm::kCentred;
  for (int j = 0; j < s.cells; ++j) {
    const double v = s.x[j + 1] - s.x[j];
    double sigma = -s.q[j];
    for (int k = 0; k < h.nmat(); ++k) {
      const MaterialField& f = s.mats[k];
      const MaterialScratch& w = h.scratch[k];
      if (!f.present(j)) continue;
      double p = f.p[j];  // p(n); centred: p(n+1) from the energy step's linearisation
      if (centred) {
        const double a = 0.5 * w.d[6 * j] * dt;  // D11 = dV / (dt V(n+1/2)): V(n) from V(n+1)
        const double dv = (f.vol[j] - f.vol[j] * (1.0 - a) / (1.0 + a)) / f.mass[j];
        const double denom = 1.0 + 0.5 * w.dpde[j] * dv;
        p = w.p_star[j];
        if (denom > 0.5) p -= w.dpde[j] * 0.5 * (w.p_star[j] - f.p[j]) * dv / denom;
      }
      sigma += f.vol[j] / v * (f.s[6 * j] - p);
    }
    h.power_lagrange[j] = sigma * (s.u[j + 1] - s.u[j]);
  }
}

void complete_lagrangian_work(Hydro& h, double dt) {
  State& s = h.state;
  for (int j = 0; j < s.cells; ++j) {
    const double m = cell_mass(s, j);
    if (!(m > 0.0)) continue;
    const double dv = h.v_new[j] - h.v_old[j];  // dt du
    const double heat = 0.5 * (h.sigma[j] * dv + dt * h.power_lagrange[j]) - h.work_materials[j];
    heat_cell(s, j, heat, m);
    s.balance.remap_lagrangian_work += heat;
  }
}

void centre_remap_energy(Hydro& h, double dt) {
  State& s = h.state;
  const int n = s.cells;
  std::vector<double>& sigma = h.sigma;  // the next kick computes them again
  std::vector<double>& mass = h.node_mass;
  stresses_and_masses(h, sigma, mass);
  for (int j = 0; j < n; ++j) {
    const double m = cell_mass(s, j);
    if (!(m > 0.0)) continue;
    const double heat = 0.5 * dt * (sigma[j] * (s.u[j + 1] - s.u[j]) - h.power_lagrange[j]);
    heat_cell(s, j, heat, m);
    s.balance.remap_centring += heat;
  }
}

}  // namespace ver::hydro
