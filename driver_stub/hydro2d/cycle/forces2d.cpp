#include "driver_stub/hydro2d/cycle/forces2d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "driver_stub/hydro2d/mesh/rz_geometry.hpp"
#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"

namespace ver::hydro2d {

namespace {

/// A velocity difference and the matching position difference along one mesh line.
struct EdgeDelta {
  double dur = 0.0, duz = 0.0, dr = 0.0, dz = 0.0;
  bool present = false;
};

bool mirrors(Boundary2d b) {
  return b == Boundary2d::kAxis || b == Boundary2d::kWall;
}

/// The r-edge of node row j from node i to i + 1, i in [-1, nr] (-1 and nr: the mirror image
/// across an axis or wall side, absent otherwise).
EdgeDelta r_edge(const RzMesh& m, const ViscosityInput& in, int i, int j) {
  EdgeDelta d;
  const auto& sides = *in.sides;
  const int row = j * (m.nr + 1);
  auto set = [&](int a, int b, double sr, double sz) {  // sr, sz: mirror signs
    d.dur = sr * (in.ur[b] - in.ur[a]);
    d.duz = sz * (in.uz[b] - in.uz[a]);
    d.dr = in.r[b] - in.r[a];
    d.dz = sz * (in.z[b] - in.z[a]);
    d.present = true;
  };
  if (i >= 0 && i < m.nr) {
    set(row + i, row + i + 1, 1.0, 1.0);
  } else if (i < 0 && mirrors(sides[static_cast<int>(Side::kRLow)])) {
    set(row, row + 1, 1.0, -1.0);  // ghost -> node 0: (u_r1 - u_r0, u_z0 - u_z1)
  } else if (i == m.nr && mirrors(sides[static_cast<int>(Side::kRHigh)])) {
    set(row + m.nr - 1, row + m.nr, 1.0, -1.0);
  }
  return d;
}

/// The z-edge of node column i from node row j to j + 1, j in [-1, nz].
EdgeDelta z_edge(const RzMesh& m, const ViscosityInput& in, int i, int j) {
  EdgeDelta d;
  const auto& sides = *in.sides;
  const int w = m.nr + 1;
  auto set = [&](int a, int b, double sr, double sz) {
    d.dur = sr * (in.ur[b] - in.ur[a]);
    d.duz = sz * (in.uz[b] - in.uz[a]);
    d.dr = sr * (in.r[b] - in.r[a]);
    d.dz = in.z[b] - in.z[a];
    d.present = true;
  };
  if (j >= 0 && j < m.nz) {
    set(j * w + i, (j + 1) * w + i, 1.0, 1.0);
  } else if (j < 0 && mirrors(sides[static_cast<int>(Side::kZLow)])) {
    set(i, w + i, -1.0, 1.0);
  } else if (j == m.nz && mirrors(sides[static_cast<int>(Side::kZHigh)])) {
    set((m.nz - 1) * w + i, m.nz * w + i, -1.0, 1.0);
  }
  return d;
}

/// The ratio of a neighbour's velocity gradient to the edge's, projected on the edge's.
double gradient_ratio(const EdgeDelta& e, const EdgeDelta& n) {
  const double le = norm2d(e.dr, e.dz), ln = norm2d(n.dr, n.dz);
  const double ger = e.dur / le, gez = e.duz / le, gnr = n.dur / ln, gnz = n.duz / ln;
  return (gnr * ger + gnz * gez) / (ger * ger + gez * gez);
}

double limiter(const EdgeDelta& e, const EdgeDelta& lo, const EdgeDelta& hi) {
  if (!lo.present && !hi.present) return 0.0;
  const double rl = lo.present ? gradient_ratio(e, lo) : gradient_ratio(e, hi);
  const double rh = hi.present ? gradient_ratio(e, hi) : rl;
  return std::max(0.0, std::min({0.5 * (rl + rh), 2.0 * rl, 2.0 * rh, 1.0}));
}

}  // namespace

void pressure_forces(const RzMesh& mesh, int j0, int j1, const double* r, const double* z,
                     const double* p_cell, double* fp, double* v) {
  std::array<double, 4> qr, qz;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < mesh.nr; ++i) {
      const int c = mesh.cell(i, j);
      gather_quad(mesh.nr, i, j, r, z, qr, qz);
      const QuadGradient g = quad_gradient(mesh.geometry, qr, qz);
      v[c] = g.volume;
      double* f = fp + 8L * c;
      for (int k = 0; k < 4; ++k) {
        f[2 * k] = p_cell[c] * g.dr[k];
        f[2 * k + 1] = p_cell[c] * g.dz[k];
      }
    }
}

void edge_viscosity(const RzMesh& mesh, int j0, int j1, const ViscosityInput& in, double* fq,
                    double* q_cell) {
  const Control2d& ctl = *in.control;
  const bool axisymmetric = mesh.geometry == Geometry::kAxisymmetric && !in.planar_area;
  std::array<double, 4> qr, qz;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < mesh.nr; ++i) {
      const int c = mesh.cell(i, j);
      double* f = fq + 8L * c;
      for (int k = 0; k < 8; ++k) f[k] = 0.0;
      q_cell[c] = 0.0;
      gather_quad(mesh.nr, i, j, in.r, in.z, qr, qz);
      const double rc = 0.25 * (qr[0] + qr[1] + qr[2] + qr[3]);
      const double zc = 0.25 * (qz[0] + qz[1] + qz[2] + qz[3]);
      // edge k: corners (a, b) and the edge with its neighbours along its mesh line
      const EdgeDelta edges[4] = {r_edge(mesh, in, i, j), z_edge(mesh, in, i + 1, j),
                                  r_edge(mesh, in, i, j + 1), z_edge(mesh, in, i, j)};
      for (int k = 0; k < 4; ++k) {
        const EdgeDelta& e = edges[k];
        const double du = norm2d(e.dur, e.duz);
        if (!(e.dur * e.dr + e.duz * e.dz < 0.0) || !(du > 0.0)) continue;
        double psi = 0.0;
        if (ctl.limiter) {
          const bool along_r = k % 2 == 0;
          const int jr = k == 0 ? j : j + 1, iz = k == 1 ? i + 1 : i;
          psi = along_r ? limiter(e, r_edge(mesh, in, i - 1, jr), r_edge(mesh, in, i + 1, jr))
                        : limiter(e, z_edge(mesh, in, iz, j - 1), z_edge(mesh, in, iz, j + 1));
        }
        const double q =
            in.rho_cell[c] * (ctl.q_quad * du + ctl.q_lin * in.c_cell[c]) * du * (1.0 - psi);
        if (!(q > 0.0)) continue;
        // corners of edge k: bottom (0, 1), right (1, 2), top (3, 2), left (0, 3), so that
        // the difference is always b - a along increasing i or j
        static constexpr int kA[4] = {0, 1, 3, 0}, kB[4] = {1, 2, 2, 3}, kOpp[4] = {2, 3, 0, 1};
        const int a = kA[k], b = kB[k];
        const double rm = 0.5 * (qr[a] + qr[b]), zm = 0.5 * (qz[a] + qz[b]);
        double area = norm2d(rc - rm, zc - zm);
        if (axisymmetric) {
          const int o = kOpp[k];
          const double ro = 0.5 * (qr[kA[o]] + qr[kB[o]]);
          area *= 2.0 * std::numbers::pi * (2.0 * rm + ro) / 3.0;
        }
        const double s = q * area / du;
        f[2 * a] += s * e.dur;
        f[2 * a + 1] += s * e.duz;
        f[2 * b] -= s * e.dur;
        f[2 * b + 1] -= s * e.duz;
        q_cell[c] = std::max(q_cell[c], q);
      }
    }
}

void deviator_forces(const RzMesh& mesh, int j0, int j1, const double* r, const double* z,
                     const double* s_cell, double* fs, ShapeIntegrals* shape) {
  std::array<double, 4> qr, qz;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < mesh.nr; ++i) {
      const int c = mesh.cell(i, j);
      gather_quad(mesh.nr, i, j, r, z, qr, qz);
      shape[c] = shape_integrals(mesh.geometry, qr, qz);
      deviator_corners(shape[c], s_cell + 4L * c, fs + 8L * c);
    }
}

}  // namespace ver::hydro2d
