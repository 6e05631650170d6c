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

/// The kinetic energy the remap removes at node i as a function of the blend b of the node's own
/// outgoing velocities, D_i(b) = c0 + c1 b + c2 b^2: its outgoing fluxes carry
/// u_i + b (w - u_i), w the van Leer velocity (h.centre_full), what comes in is fixed
/// (h.centre_u, the neighbours' blends), and M' = M + in - out the node mass the fluxes leave.
/// Written in the node's own frame (Galilean invariant, no cancellation of large kinetic
/// energies): with a = the signed masses entering (leaving: < 0) and v their velocities relative
/// to u_i, D_i = 0.5 (sum a v^2 - (sum a v)^2 / M'). c0 = D_i(0) >= 0 (donor cell: a mixture's
/// loss), c2 <= 0 (concave). `scale` is the size of the terms, for the round-off test.
struct LossInBlend {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0, scale = 0.0;
  double at(double b) const { return c0 + b * (c1 + b * c2); }
};

LossInBlend loss_in_blend(const Hydro& h, int i) {
  const State& s = h.state;
  const int n = s.cells;
  const double u = s.u[i];
  double mass = h.node_mass[i], p = 0.0, k = 0.0, a_out = 0.0, b_out = 0.0, scale = 0.0;
  const auto fixed = [&](double a, double v) {
    mass += a;
    p += a * v;
    k += a * v * v;
    scale += std::abs(a) * v * v;
  };
  const auto centre = [&](double a, int j) {  // a > 0: into node i through the centre of cell j
    if (a > 0.0) return fixed(a, h.centre_u[j] - u);
    const double r = h.centre_full[j] - u;  // leaving: node i is its upwind node
    mass += a;
    a_out += a * r;
    b_out += a * r * r;
    scale += std::abs(a) * r * r;
  };
  if (i > 0) centre(0.5 * (h.face_mass[i - 1] + h.face_mass[i]), i - 1);
  if (i < n) centre(-0.5 * (h.face_mass[i] + h.face_mass[i + 1]), i);
  if (i == 0) fixed(h.face_mass[0], boundary_velocity(h, 0) - u);
  if (i == n) fixed(-h.face_mass[n], boundary_velocity(h, n) - u);
  LossInBlend d;
  if (!(mass > 0.0)) return d;
  d.c0 = 0.5 * (k - p * p / mass);
  d.c1 = -p * a_out / mass;
  d.c2 = 0.5 * (b_out - a_out * a_out / mass);
  d.scale = 0.5 * scale;
  return d;
}

/// The largest blend in [0, b] whose loss is >= 0: the positive root of the concave quadratic
/// (D(0) = c0 >= 0), in the form without cancellation.
double largest_non_negative_blend(const LossInBlend& d, double b) {
  if (!(d.c2 < 0.0)) return b;  // no outgoing velocity to blend
  const double c0 = std::max(d.c0, 0.0);
  const double disc = std::sqrt(d.c1 * d.c1 - 4.0 * d.c2 * c0);
  double root = 0.0;
  if (d.c1 >= 0.0) {
    root = (d.c1 + disc) / (-2.0 * d.c2);
  } else if (disc - d.c1 > 0.0) {
    root = 2.0 * c0 / (disc - d.c1);
  }
  return std::clamp(root, 0.0, b);
}

/// Makes every node's loss non-negative (docs/host.md section 5, "Energy"): a node whose loss
/// with the van Leer velocities would be negative blends the velocities its mass leaves with
/// towards its own (donor cell at blend 0, where its loss is a mixture's, >= 0, whatever its
/// inflows carry): it takes the largest blend whose loss is >= 0, a continuous function of the
/// state (an all-or-nothing switch to donor cell flipped on the sign of a round-off loss in
/// uniform flow and moved the next front's velocity: section 5). The receivers' losses change
/// only through their inflows; the pass repeats until no node is negative beyond round-off
/// (1e-14 of its terms). Blends only decrease, so each pass changes at least one node or stops.
void limit_to_positive_losses(Hydro& h) {
  const State& s = h.state;
  const int n = s.cells;
  std::vector<double>& blend = h.node_blend;
  std::fill(blend.begin(), blend.end(), 1.0);
  const auto apply = [&](int i) {
    if (i < n && h.face_mass[i] + h.face_mass[i + 1] > 0.0)
      h.centre_u[i] = s.u[i] + blend[i] * (h.centre_full[i] - s.u[i]);
    if (i > 0 && h.face_mass[i - 1] + h.face_mass[i] < 0.0)
      h.centre_u[i - 1] = s.u[i] + blend[i] * (h.centre_full[i - 1] - s.u[i]);
  };
  for (int pass = 0; pass <= n + 1; ++pass) {
    bool changed = false;
    for (int i = 0; i <= n; ++i) {
      const LossInBlend d = loss_in_blend(h, i);
      if (!(d.at(blend[i]) < -1e-14 * d.scale)) continue;
      const double b = largest_non_negative_blend(d, blend[i]);
      if (!(b < blend[i])) continue;
      blend[i] = b;
      apply(i);
      changed = true;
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
  h.centre_full.resize(static_cast<std::size_t>(n));
  h.node_blend.resize(static_cast<std::size_t>(n) + 1);
  node_masses(s, M);
  for (int j = 0; j < n; ++j) {
    const double phi = 0.5 * (h.face_mass[j] + h.face_mass[j + 1]);
    h.centre_full[j] = phi == 0.0 ? 0.0 : face_value(h, s.u, j, phi);
    h.centre_u[j] = h.centre_full[j];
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
