#include "driver_stub/hydro2d/remap/remap_energy2d.hpp"

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro2d/remap/remap_momentum2d.hpp"

namespace ver::hydro2d {

namespace {

/// A negative energy this small against the cell's kinetic energy and heat is round-off.
constexpr double kRoundOff = 1e-12;

/// A node's loss this small against its kinetic-energy terms is their round-off: not returned
/// (counted as removed energy, so the balance still closes).
constexpr double kNoise = 1e-14;

/// Nodes [n0, n1): the kinetic energy each lost (w.node_ke becomes the loss), what it cannot
/// return counted in `sums`.
void node_losses(const State2d& s, Remap2dWork& w, bool debar, int n0, int n1, ChunkSums2d& sums) {
  std::vector<double>& loss = w.node_ke;  // before (+ in - out) -> the loss
  const std::vector<double>& M = w.node_mass;
  for (int n = n0; n < n1; ++n) {
    const double after = 0.5 * M[n] * (s.ur[n] * s.ur[n] + s.uz[n] * s.uz[n]);
    const double scale = std::abs(loss[n]) + after;
    loss[n] -= after;
    sums.ke_loss += loss[n];
    sums.most_negative = std::min(sums.most_negative, loss[n]);
    // nowhere to put it (no mass), or the round-off of the node's kinetic-energy terms (a
    // uniform flow: heating a cold gas with it would give it a sound speed of sqrt(1e-16))
    if (!(M[n] > 0.0) || std::abs(loss[n]) <= kNoise * scale) {
      if (debar) sums.energy_removed += loss[n];
      loss[n] = 0.0;
    }
  }
}

/// Cell rows [j0, j1): each cell takes its share of its nodes' losses (DeBar).
void heat_rows(State2d& s, const Remap2dWork& w, int j0, int j1, ChunkSums2d& sums) {
  const RzMesh& m = s.mesh;
  const std::vector<double>& loss = w.node_ke;
  const std::vector<double>& M = w.node_mass;
  for (int j = j0; j < j1; ++j)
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
      double kinetic = 0.0;  // the largest specific kinetic energy of the cell's nodes
      for (const int n : {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)})
        kinetic = std::max(kinetic, 0.5 * (s.ur[n] * s.ur[n] + s.uz[n] * s.uz[n]));
      // a loss by mass; a gain (heat < 0) from the materials in proportion to their internal
      // energy, as the Lagrangian step's rest (energy2d.cpp): a cold trace cannot pay it
      double held = 0.0;
      for (const auto& f : s.mats)
        if (f.mass[c] > 0.0) held += std::max(f.mass[c] * f.e[c], 0.0);
      const bool by_energy = heat < 0.0 && held > 0.0;
      for (auto& f : s.mats) {
        if (!(f.mass[c] > 0.0)) continue;
        f.e[c] += by_energy ? heat * std::max(f.e[c], 0.0) / held : heat / cm;
        // a negative energy at the round-off of the loss (a cold gas): set to zero, the energy
        // this adds counted (the Lagrangian step's floor, energy2d.cpp)
        if (f.e[c] < 0.0 && -f.e[c] <= kRoundOff * std::max(kinetic, std::abs(heat / cm))) {
          sums.energy_removed += f.e[c] * f.mass[c];
          f.e[c] = 0.0;
        }
      }
      sums.ke_returned += heat;
    }
}

}  // namespace

double return_kinetic_energy(State2d& s, Remap2dWork& w, bool debar,
                             const std::array<hydro::BoundarySide, 4>& edges,
                             hydro::BlockPool* pool) {
  const RzMesh& m = s.mesh;
  const auto wall = [&](int edge) { return edges[edge].kind == hydro::BoundaryKind::kWall; };
  const bool axis = m.geometry == Geometry::kAxisymmetric && m.r[0] == 0.0;
  for (int j = 0; j <= m.nz; ++j) {
    if (axis || wall(0)) s.ur[m.node(0, j)] = 0.0;
    if (wall(1)) s.ur[m.node(m.nr, j)] = 0.0;
  }
  for (int i = 0; i <= m.nr; ++i) {
    if (wall(2)) s.uz[m.node(i, 0)] = 0.0;
    if (wall(3)) s.uz[m.node(i, m.nz)] = 0.0;
  }
  // the nodes' losses, then the cells' heat, by rows on the pool; the chunks' sums added in
  // chunk order
  double most_negative = 0.0;
  std::vector<ChunkSums2d>& nodes = w.chunk_sums(line_chunks(m.nz + 1));
  for_rows(pool, m.nz + 1, [&](int k, int j0, int j1) {
    node_losses(s, w, debar, m.node(0, j0), m.node(0, j1), nodes[k]);
  });
  for (const ChunkSums2d& part : nodes) {
    s.balance.remap_ke_loss += part.ke_loss;
    s.balance.energy_removed += part.energy_removed;
    most_negative = std::min(most_negative, part.most_negative);
  }
  if (!debar) return most_negative;
  std::vector<ChunkSums2d>& cells = w.chunk_sums(line_chunks(m.nz));
  for_rows(pool, m.nz, [&](int k, int j0, int j1) { heat_rows(s, w, j0, j1, cells[k]); });
  for (const ChunkSums2d& part : cells) {
    s.balance.energy_removed += part.energy_removed;
    s.balance.remap_ke_returned += part.ke_returned;
  }
  return most_negative;
}

}  // namespace ver::hydro2d
