#include "driver_stub/hydro2d/remap/remap_momentum2d.hpp"

#include <cmath>

#include "driver_stub/hydro/remap/van_leer.hpp"

namespace ver::hydro2d {

namespace {

/// Node p of node line q of the sweep (rows of nodes for r, columns for z).
int node_of(const RzMesh& m, const Axis& axis, int q, int p) {
  return axis.along_r ? m.node(p, q) : m.node(q, p);
}

/// The fixed coordinate of node p along the sweep.
double coordinate(const RzMesh& m, const Axis& axis, int p) {
  return axis.along_r ? m.r[p] : m.z[p];
}

/// The value of the node field v carried by the mass phi crossing the dual face between nodes
/// p and p + 1 of node line q: the upwind node's, van Leer limited between nodes with mass.
double face_value(const RzMesh& m, const Axis& axis, const std::vector<double>& M,
                  const std::vector<double>& v, int q, int p, double phi, double swept,
                  bool second_order) {
  const int n = axis.length();
  const int d = phi > 0.0 ? p : p + 1;
  const int at = node_of(m, axis, q, d);
  double value = v[at];
  if (second_order && d > 0 && d < n) {
    const int lo = node_of(m, axis, q, d - 1), hi = node_of(m, axis, q, d + 1);
    if (M[lo] > 0.0 && M[at] > 0.0 && M[hi] > 0.0) {
      const double x = coordinate(m, axis, d);
      const double c = 0.5 * (coordinate(m, axis, p) + coordinate(m, axis, p + 1));
      const double offset = phi > 0.0 ? (c - 0.5 * swept) - x : (c + 0.5 * swept) - x;
      const double slope = hydro::van_leer((v[at] - v[lo]) / (x - coordinate(m, axis, d - 1)),
                                           (v[hi] - v[at]) / (coordinate(m, axis, d + 1) - x));
      value += slope * offset;
    }
  }
  return value;
}

/// z sweep: the share of node column q's nodes in the cells of cell column c (q - 1 or q).
double column_share(const RzMesh& m, int q, int c) {
  return corner_share(m, c, c != q);
}

/// The weight of cell face f (p or p + 1) of cell line `line` in the mass through dual face p
/// of node line q, so that the nodes' mass changes are their shares of their cells'.
double dual_weight(const RzMesh& m, const Axis& axis, int q, int line, int p, int f) {
  if (!axis.along_r) return column_share(m, q, line);
  return f == p ? corner_share(m, p, true) : corner_share(m, p, false);
}

/// Moves the momentum and kinetic energy along node lines [q0, q1) of the sweep (each line
/// writes its own nodes' sums only); what enters and leaves through the edges and the faces
/// set to donor cell are counted in `sums`.
void momentum_lines(const State2d& s, const Axis& axis, const Remap2dOptions& options,
                    Remap2dWork& w, int q0, int q1, ChunkSums2d& sums) {
  const bool second_order = options.momentum_second_order;
  const RzMesh& m = s.mesh;
  const int n = axis.length(), lines = axis.lines();
  const std::vector<double>& dv = axis.along_r ? w.dv_r : w.dv_z;
  const std::vector<double>& M = w.node_mass;
  // one node line's dual faces: the mass through each, the velocity it carries, and whether
  // that is the donor's
  const auto faces_per_line = static_cast<std::size_t>(n + 1);
  std::vector<double> phi(faces_per_line), vr(faces_per_line), vz(faces_per_line);
  std::vector<char> first(faces_per_line);
  for (int q = q0; q < q1; ++q) {  // node line q touches cell lines q - 1 and q
    // the mass through the dual face p (between nodes p and p + 1) and the velocity it
    // carries; the mesh's edges: half of the two edge faces' mass (towards +), the edge
    // node's velocity
    for (int p = 0; p < n; ++p) {
      double shift = 0.0;
      int faces = 0;
      phi[p] = 0.0;
      for (int line = q - 1; line <= q; ++line) {
        if (line < 0 || line >= lines) continue;
        for (int f = p; f <= p + 1; ++f) {
          phi[p] += dual_weight(m, axis, q, line, p, f) * w.face_mass[axis.face(line, f)];
          double wf = 0.0;
          face_shift(m, axis, line, f, dv[axis.face(line, f)], wf);
          shift += wf;
          ++faces;
        }
      }
      first[p] = !second_order;
      const double swept = std::abs(shift / faces);
      vr[p] = face_value(m, axis, M, s.ur, q, p, phi[p], swept, second_order);
      vz[p] = face_value(m, axis, M, s.uz, q, p, phi[p], swept, second_order);
    }
    double edge[2] = {0.0, 0.0};
    for (int line = q - 1; line <= q; ++line)
      if (line >= 0 && line < lines) {
        const double share = axis.along_r ? 0.5 : 2.0 * column_share(m, q, line);
        edge[0] += share * w.face_mass[axis.face(line, 0)];
        edge[1] += share * w.face_mass[axis.face(line, n)];
      }
    // the velocity an edge's flux carries: an inflow's normal velocity with the edge node's
    // tangential one, or the edge node's
    double edge_ur[2], edge_uz[2];
    for (const int side : {0, 1}) {
      const int a = node_of(m, axis, q, side == 0 ? 0 : n);
      const double into = side == 0 ? edge[0] : -edge[1];
      const hydro::BoundarySide& ext = options.edges[edge_index(axis.along_r, side == 0 ? 0 : n)];
      const bool inflow = into > 0.0 && ext.kind == hydro::BoundaryKind::kInflow;
      edge_ur[side] = inflow && axis.along_r ? ext.u_ext : s.ur[a];  // tangential: the node's
      edge_uz[side] = inflow && !axis.along_r ? ext.u_ext : s.uz[a];
    }
    // the safeguard: a node whose loss in this sweep would be negative (the limited values
    // steepen the velocity there) gets the donor's velocity on its two dual faces, until no
    // node gains kinetic energy (donor-cell values cannot: remap_energy2d.hpp)
    for (int pass = 0; pass <= n + 1; ++pass) {
      bool changed = false;
      for (int p = 0; p <= n; ++p) {
        const int a = node_of(m, axis, q, p);
        const double ur = s.ur[a], uz = s.uz[a];
        double mass = M[a], pr = M[a] * ur, pz = M[a] * uz, ke = 0.5 * M[a] * (ur * ur + uz * uz);
        double scale = ke;
        auto carry = [&](double f, double v_r, double v_z) {  // f > 0 into the node
          mass += f;
          pr += f * v_r;
          pz += f * v_z;
          const double k = 0.5 * f * (v_r * v_r + v_z * v_z);
          ke += k;
          scale += std::abs(k);
        };
        if (p > 0) carry(phi[p - 1], vr[p - 1], vz[p - 1]);
        if (p < n) carry(-phi[p], vr[p], vz[p]);
        if (p == 0) carry(edge[0], edge_ur[0], edge_uz[0]);
        if (p == n) carry(-edge[1], edge_ur[1], edge_uz[1]);
        if (!(mass > 0.0)) continue;
        const double loss = ke - 0.5 * (pr * pr + pz * pz) / mass;
        if (loss >= -1e-13 * scale) continue;
        for (const int f : {p - 1, p}) {
          if (f < 0 || f >= n || first[f]) continue;
          const int d = node_of(m, axis, q, phi[f] > 0.0 ? f : f + 1);
          vr[f] = s.ur[d];
          vz[f] = s.uz[d];
          first[f] = 1;
          changed = true;
          ++sums.first_order_faces;
        }
      }
      if (!changed) break;
    }
    for (int p = 0; p < n; ++p) {
      if (phi[p] == 0.0) continue;
      const double ke = 0.5 * phi[p] * (vr[p] * vr[p] + vz[p] * vz[p]);
      const int a = node_of(m, axis, q, p), b = node_of(m, axis, q, p + 1);
      w.pr[a] -= phi[p] * vr[p];
      w.pz[a] -= phi[p] * vz[p];
      w.node_ke[a] -= ke;
      w.pr[b] += phi[p] * vr[p];
      w.pz[b] += phi[p] * vz[p];
      w.node_ke[b] += ke;
    }
    for (const int side : {0, 1}) {
      const double f = side == 0 ? edge[0] : -edge[1];  // + into the mesh
      if (f == 0.0) continue;
      const int a = node_of(m, axis, q, side == 0 ? 0 : n);
      const double ur = edge_ur[side], uz = edge_uz[side];
      const double ke = 0.5 * std::abs(f) * (ur * ur + uz * uz);
      w.pr[a] += f * ur;
      w.pz[a] += f * uz;
      if (f > 0.0) {
        w.node_ke[a] += ke;
        sums.energy_in += ke;
      } else {
        w.node_ke[a] -= ke;
        sums.energy_out += ke;
      }
    }
  }
}

}  // namespace

double corner_share(const RzMesh& mesh, int i, bool right) {
  if (mesh.geometry == Geometry::kPlanar) return 0.25;
  const double ra = mesh.r[i], rb = mesh.r[i + 1];
  const double rn = right ? rb : ra, ro = right ? ra : rb;
  return (2.0 * rn + ro) / (6.0 * (ra + rb));
}

void remap_node_mass_rows(const State2d& s, int j0, int j1, double* mass) {
  const RzMesh& m = s.mesh;
  // each column's left and right corner shares (corner_share), computed once per call
  std::vector<double> share(2 * static_cast<std::size_t>(m.nr));
  for (int i = 0; i < m.nr; ++i) {
    share[2 * i] = corner_share(m, i, false);
    share[2 * i + 1] = corner_share(m, i, true);
  }
  // the cells (i - 1, j - 1), (i, j - 1), (i - 1, j), (i, j) in cell order and the node's
  // corner in each (right, left, right, left): the sum of a scatter over the cells in cell
  // order, bit for bit
  static constexpr int kDi[4] = {-1, 0, -1, 0}, kDj[4] = {-1, -1, 0, 0};
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i <= m.nr; ++i) {
      double sum = 0.0;
      for (int q = 0; q < 4; ++q) {
        const int ci = i + kDi[q], cj = j + kDj[q];
        if (ci < 0 || ci >= m.nr || cj < 0 || cj >= m.nz) continue;
        const int c = m.cell(ci, cj);
        double cm = 0.0;
        for (const auto& f : s.mats) cm += f.mass[c];
        sum += cm * share[2 * ci + (kDi[q] < 0 ? 1 : 0)];
      }
      mass[m.node(i, j)] = sum;
    }
}

void remap_node_masses(const State2d& s, std::vector<double>& mass, hydro::BlockPool* pool) {
  mass.resize(static_cast<std::size_t>(s.mesh.nodes()));
  for_rows(pool, s.mesh.nz + 1,
           [&](int, int j0, int j1) { remap_node_mass_rows(s, j0, j1, mass.data()); });
}

void begin_momentum(const State2d& s, Remap2dWork& w, hydro::BlockPool* pool) {
  const RzMesh& m = s.mesh;
  remap_node_masses(s, w.node_mass, pool);
  for_rows(pool, m.nz + 1, [&](int, int j0, int j1) {
    for (int n = m.node(0, j0); n < m.node(0, j1); ++n) {
      const double M = w.node_mass[n];
      w.pr[n] = M * s.ur[n];
      w.pz[n] = M * s.uz[n];
      w.node_ke[n] = 0.5 * M * (s.ur[n] * s.ur[n] + s.uz[n] * s.uz[n]);
    }
  });
}

void momentum_sweep(State2d& s, const Axis& axis, const Remap2dOptions& options, Remap2dWork& w) {
  const RzMesh& m = s.mesh;
  // the node lines run on the pool, in chunks summed in chunk order
  const int node_lines = axis.lines() + 1;
  std::vector<ChunkSums2d>& parts = w.chunk_sums(line_chunks(node_lines));
  for_line_chunks(options.pool, node_lines, [&](int chunk, int q0, int q1) {
    momentum_lines(s, axis, options, w, q0, q1, parts[chunk]);
  });
  for (const ChunkSums2d& part : parts) {
    w.first_order_faces += part.first_order_faces;
    s.balance.energy_in += part.energy_in;
    s.balance.energy_out += part.energy_out;
  }
  remap_node_masses(s, w.node_mass, options.pool);
  for_rows(options.pool, m.nz + 1, [&](int, int j0, int j1) {
    for (int k = m.node(0, j0); k < m.node(0, j1); ++k) {
      const double mass = w.node_mass[k];
      s.ur[k] = mass > 0.0 ? w.pr[k] / mass : 0.0;
      s.uz[k] = mass > 0.0 ? w.pz[k] / mass : 0.0;
    }
  });
}

}  // namespace ver::hydro2d
