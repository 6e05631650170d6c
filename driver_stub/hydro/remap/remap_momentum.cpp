#include "driver_stub/hydro/remap/remap_momentum.hpp"

#include <cmath>

#include "driver_stub/hydro/remap/van_leer.hpp"

namespace ver::hydro {

namespace {

/// Node masses of the staggered grid: half of each neighbouring cell's mass.
void node_masses(const State& s, std::vector<double>& M) {
  const int n = s.cells;
  for (int i = 0; i <= n; ++i) M[i] = 0.0;
  for (int j = 0; j < n; ++j) {
    const double m = cell_mass(s, j);
    M[j] += 0.5 * m;
    M[j + 1] += 0.5 * m;
  }
}

/// The value of the node field v that the mass crossing the centre of cell j carries (phi > 0:
/// rightwards): the upwind node's, van Leer limited between nodes with mass.
double face_value(const Hydro& h, const std::vector<double>& v, int j, double phi) {
  const State& s = h.state;
  const std::vector<double>& M = h.node_mass;
  const int n = s.cells;
  const int d = phi > 0.0 ? j : j + 1;  // upwind node
  double value = v[d];
  if (d > 0 && d < n && M[d - 1] > 0.0 && M[d] > 0.0 && M[d + 1] > 0.0) {
    const double swept = std::abs(0.5 * (h.delta[j] + h.delta[j + 1]));
    const double c = 0.5 * (s.x[j] + s.x[j + 1]);  // the centre of cell j
    const double offset = phi > 0.0 ? (c - 0.5 * swept) - s.x[d] : (c + 0.5 * swept) - s.x[d];
    const double slope = van_leer((v[d] - v[d - 1]) / (s.x[d] - s.x[d - 1]),
                                  (v[d + 1] - v[d]) / (s.x[d + 1] - s.x[d]));
    value += slope * offset;
  }
  return value;
}

}  // namespace

void momentum_fluxes(Hydro& h) {
  State& s = h.state;
  const int n = s.cells;
  std::vector<double>& P = h.node_momentum;
  std::vector<double>& M = h.node_mass;  // Lagrangian node masses
  node_masses(s, M);
  for (int i = 0; i <= n; ++i) {
    P[i] = M[i] * s.u[i];
    h.node_ke[i] = 0.5 * M[i] * s.u[i] * s.u[i];  // return_kinetic_energy
  }
  // through the cell centres
  for (int j = 0; j < n; ++j) {
    const double phi = 0.5 * (h.face_mass[j] + h.face_mass[j + 1]);
    if (phi == 0.0) continue;
    const double u = face_value(h, s.u, j, phi);
    P[j] -= phi * u;
    P[j + 1] += phi * u;
    h.node_ke[j] -= 0.5 * phi * u * u;  // the kinetic energy the momentum flux carries
    h.node_ke[j + 1] += 0.5 * phi * u * u;
  }
  // through the boundary faces: the inflow's velocity, or the boundary node's own
  for (const bool left : {true, false}) {
    const int i = left ? 0 : n;
    const double phi = h.face_mass[i];
    if (phi == 0.0) continue;
    const bool inwards = left ? phi > 0.0 : phi < 0.0;
    const BoundarySide& side = left ? h.left : h.right;
    const double u = inwards && side.kind == BoundaryKind::kInflow ? side.u_ext : s.u[i];
    P[i] += left ? phi * u : -phi * u;
    const double ke = 0.5 * std::abs(phi) * u * u;
    if (inwards) {
      s.balance.energy_in += ke;
      h.node_ke[i] += ke;
    } else {
      s.balance.energy_out += ke;
      h.node_ke[i] -= ke;
    }
  }
}

void finish_momentum(Hydro& h) {
  State& s = h.state;
  const int n = s.cells;
  std::vector<double>& M = h.node_mass;
  node_masses(s, M);
  for (int i = 0; i <= n; ++i) {
    s.u[i] = M[i] > 0.0 ? h.node_momentum[i] / M[i] : 0.0;
  }
}

}  // namespace ver::hydro
