#include "driver_stub/hydro/remap/remap_momentum.hpp"

#include <algorithm>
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

/// The velocity the mass through boundary face i (0 or n) carries: the inflow's when it enters
/// through an inflow side, the boundary node's own otherwise.
double boundary_velocity(const Hydro& h, int i) {
  const double phi = h.face_mass[i];
  const bool inwards = i == 0 ? phi > 0.0 : phi < 0.0;
  const BoundarySide& side = i == 0 ? h.left : h.right;
  return inwards && side.kind == BoundaryKind::kInflow ? side.u_ext : h.state.u[i];
}

/// The kinetic energy the remap removes at node i with the centre velocities h.centre_u and the
/// node mass the fluxes leave (M + in - out), written in the node's own frame (Galilean
/// invariant, no cancellation of large kinetic energies): with a = the signed masses entering
/// (leaving: < 0) and v their velocities relative to u_i,
///   D_i = 0.5 (sum a v^2 - (sum a v)^2 / M'),
/// >= 0 when nothing leaves with a velocity other than u_i (a mixture's kinetic energy is at most
/// the sum of its parts'), possibly < 0 when a limited second-order velocity leaves.
double predicted_loss(const Hydro& h, int i) {
  const State& s = h.state;
  const int n = s.cells;
  double mass = h.node_mass[i], p = 0.0, k = 0.0;
  const auto add = [&](double a, double v) {
    mass += a;
    p += a * v;
    k += a * v * v;
  };
  const double u = s.u[i];
  if (i > 0) add(0.5 * (h.face_mass[i - 1] + h.face_mass[i]), h.centre_u[i - 1] - u);
  if (i < n) add(-0.5 * (h.face_mass[i] + h.face_mass[i + 1]), h.centre_u[i] - u);
  if (i == 0) add(h.face_mass[0], boundary_velocity(h, 0) - u);
  if (i == n) add(-h.face_mass[n], boundary_velocity(h, n) - u);
  if (!(mass > 0.0)) return 0.0;
  return 0.5 * (k - p * p / mass);
}

/// Makes every node's loss non-negative (docs/host.md section 5, "Energy"): a node whose loss
/// with the van Leer velocities would be negative sends its mass out with its own velocity
/// (donor cell) instead; its loss is then a mixture's, >= 0, whatever its inflows carry, and the
/// receivers' losses can only change through their inflows, which keeps theirs a mixture's too.
/// Repeated until no node is negative; each pass limits at least one more node or stops.
void limit_to_positive_losses(Hydro& h) {
  const State& s = h.state;
  const int n = s.cells;
  std::vector<char>& limited = h.node_limited;
  std::fill(limited.begin(), limited.end(), 0);
  for (int pass = 0; pass <= n + 1; ++pass) {
    bool changed = false;
    for (int i = 0; i <= n; ++i) {
      if (limited[i] || !(predicted_loss(h, i) < 0.0)) continue;
      limited[i] = 1;
      changed = true;
      if (i < n && h.face_mass[i] + h.face_mass[i + 1] > 0.0) h.centre_u[i] = s.u[i];
      if (i > 0 && h.face_mass[i - 1] + h.face_mass[i] < 0.0) h.centre_u[i - 1] = s.u[i];
    }
    if (!changed) break;
  }
}

}  // namespace

void momentum_fluxes(Hydro& h) {
  State& s = h.state;
  const int n = s.cells;
  std::vector<double>& P = h.node_momentum;
  std::vector<double>& M = h.node_mass;  // Lagrangian node masses
  h.centre_u.resize(static_cast<std::size_t>(n));
  h.node_limited.resize(static_cast<std::size_t>(n) + 1);
  node_masses(s, M);
  for (int j = 0; j < n; ++j) {
    const double phi = 0.5 * (h.face_mass[j] + h.face_mass[j + 1]);
    h.centre_u[j] = phi == 0.0 ? 0.0 : face_value(h, s.u, j, phi);
  }
  limit_to_positive_losses(h);
  for (int i = 0; i <= n; ++i) {
    P[i] = M[i] * s.u[i];
    h.node_ke[i] = 0.5 * M[i] * s.u[i] * s.u[i];  // return_kinetic_energy
  }
  // through the cell centres
  for (int j = 0; j < n; ++j) {
    const double phi = 0.5 * (h.face_mass[j] + h.face_mass[j + 1]);
    if (phi == 0.0) continue;
    const double u = h.centre_u[j];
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
    const double u = boundary_velocity(h, i);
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
