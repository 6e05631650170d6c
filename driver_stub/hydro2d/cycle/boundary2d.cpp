#include "driver_stub/hydro2d/cycle/boundary2d.hpp"

#include <algorithm>
#include <numbers>

#include "driver_stub/hydro2d/cycle/rows2d.hpp"

namespace ver::hydro2d {

namespace {

constexpr double kTinyMass = 1e-300;

bool constrains(Boundary2d b) {
  return b == Boundary2d::kAxis || b == Boundary2d::kWall;
}

/// Adds the exterior force of one transmissive or inflow boundary edge (p -> q, counterclockwise in
/// its cell) to its two nodes. `normal_r`: the side's normal is along r (else along z).
void edge_force(Work2d& w, const State2d& s, int p, int q, double p_ext, double z_imp,
                bool normal_r) {
  const double dr = s.r[q] - s.r[p], dz = s.z[q] - s.z[p];
  const double nr = dz, nz = -dr;  // outward normal times the edge's length
  const bool axisymmetric = s.mesh.geometry == Geometry::kAxisymmetric;
  for (int end = 0; end < 2; ++end) {
    const int a = end == 0 ? p : q, b = end == 0 ? q : p;
    const double weight =
        axisymmetric ? 2.0 * std::numbers::pi * (2.0 * s.r[a] + s.r[b]) / 6.0 : 0.5;
    const double ar = weight * nr, az = weight * nz;
    w.ext_r[a] -= p_ext * ar;
    w.ext_z[a] -= p_ext * az;
    if (normal_r)
      w.imp_r[a] += z_imp * std::abs(ar);
    else
      w.imp_z[a] += z_imp * std::abs(az);
  }
}

/// Runs f(n) for the nodes on the mesh's edges, in increasing node order (the only nodes
/// edge_force writes: the other nodes' exterior forces stay at the set-up's zeros).
template <class F>
void for_edge_nodes(const RzMesh& m, const F& f) {
  for (int j = 0; j <= m.nz; ++j) {
    const bool whole = j == 0 || j == m.nz;
    for (int i = 0; i <= m.nr; i += (whole || i == m.nr) ? 1 : m.nr) f(m.node(i, j));
  }
}

void exterior_forces(Host2d& h) {
  Work2d& w = h.work;
  const State2d& s = h.state;
  const RzMesh& m = s.mesh;
  for_edge_nodes(m, [&](int n) { w.ext_r[n] = w.ext_z[n] = w.imp_r[n] = w.imp_z[n] = 0.0; });
  const int nr = m.nr, nz = m.nz;
  // transmissive: the cell's impedance; inflow: the inflow state's (work.z_side)
  const auto exterior = [&](Side side) {
    const Boundary2d b = h.side(side);
    return b == Boundary2d::kTransmissive || b == Boundary2d::kInflow;
  };
  const auto impedance = [&](Side side, int c) {
    return h.side(side) == Boundary2d::kInflow ? w.z_side[static_cast<int>(side)]
                                               : w.rho_cell[c] * w.c_cell[c];
  };
  if (exterior(Side::kRLow))
    for (int j = 0; j < nz; ++j) {
      const int c = m.cell(0, j);
      edge_force(w, s, m.node(0, j + 1), m.node(0, j), w.p_ext[j], impedance(Side::kRLow, c), true);
    }
  if (exterior(Side::kRHigh))
    for (int j = 0; j < nz; ++j) {
      const int c = m.cell(nr - 1, j);
      edge_force(w, s, m.node(nr, j), m.node(nr, j + 1), w.p_ext[nz + j],
                 impedance(Side::kRHigh, c), true);
    }
  if (exterior(Side::kZLow))
    for (int i = 0; i < nr; ++i) {
      const int c = m.cell(i, 0);
      edge_force(w, s, m.node(i, 0), m.node(i + 1, 0), w.p_ext[2 * nz + i],
                 impedance(Side::kZLow, c), false);
    }
  if (exterior(Side::kZHigh))
    for (int i = 0; i < nr; ++i) {
      const int c = m.cell(i, nz - 1);
      edge_force(w, s, m.node(i + 1, nz), m.node(i, nz), w.p_ext[2 * nz + nr + i],
                 impedance(Side::kZHigh, c), false);
    }
}

}  // namespace

void constrain_velocities(const Setup2d& setup, const RzMesh& m, double* ur, double* uz) {
  const auto side = [&](Side s) { return setup.sides[static_cast<int>(s)]; };
  for (int j = 0; j <= m.nz; ++j) {
    if (constrains(side(Side::kRLow))) ur[m.node(0, j)] = 0.0;
    if (constrains(side(Side::kRHigh))) ur[m.node(m.nr, j)] = 0.0;
  }
  for (int i = 0; i <= m.nr; ++i) {
    if (constrains(side(Side::kZLow))) uz[m.node(i, 0)] = 0.0;
    if (constrains(side(Side::kZHigh))) uz[m.node(i, m.nz)] = 0.0;
  }
}

double update_velocities(Host2d& h, double dt) {
  Work2d& w = h.work;
  State2d& s = h.state;
  exterior_forces(h);
  const int per_row = s.mesh.nr + 1;
  for_row_chunks(h, s.mesh.nz + 1, [&](int, int j0, int j1) {
    for (int n = j0 * per_row; n < j1 * per_row; ++n) {
      const double m = w.node_mass[n];
      if (!(m > kTinyMass)) {
        s.ur[n] = 0.0;
        s.uz[n] = 0.0;
        continue;
      }
      const double ar = 0.5 * dt * w.imp_r[n] / m, az = 0.5 * dt * w.imp_z[n] / m;
      s.ur[n] = (w.ur0[n] * (1.0 - ar) + dt * (w.fr[n] + w.ext_r[n]) / m) / (1.0 + ar);
      s.uz[n] = (w.uz0[n] * (1.0 - az) + dt * (w.fz[n] + w.ext_z[n]) / m) / (1.0 + az);
    }
  });
  constrain_velocities(h.setup, s.mesh, s.ur.data(), s.uz.data());
  double work = 0.0;  // the edge nodes in node order: the sum over every node's, bit for bit
  for_edge_nodes(s.mesh, [&](int n) {
    if (w.ext_r[n] == 0.0 && w.ext_z[n] == 0.0 && w.imp_r[n] == 0.0 && w.imp_z[n] == 0.0) return;
    const double mr = 0.5 * (w.ur0[n] + s.ur[n]), mz = 0.5 * (w.uz0[n] + s.uz[n]);
    work += dt * ((w.ext_r[n] - w.imp_r[n] * mr) * mr + (w.ext_z[n] - w.imp_z[n] * mz) * mz);
  });
  return work;
}

}  // namespace ver::hydro2d
