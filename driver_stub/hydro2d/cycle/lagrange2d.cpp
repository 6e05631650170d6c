#include "driver_stub/hydro2d/cycle/lagrange2d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/cycle/volume_share.hpp"
#include "driver_stub/hydro2d/cycle/boundary2d.hpp"
#include "driver_stub/hydro2d/cycle/deviator2d.hpp"
#include "driver_stub/hydro2d/cycle/energy2d.hpp"
#include "driver_stub/hydro2d/cycle/forces2d.hpp"
#include "driver_stub/hydro2d/cycle/node_mass2d.hpp"
#include "driver_stub/hydro2d/cycle/rows2d.hpp"
#include "driver_stub/hydro2d/cycle/runs2d.hpp"
#include "driver_stub/hydro2d/cycle/state_copy2d.hpp"
#include "driver_stub/hydro2d/cycle/thermo2d.hpp"
#include "driver_stub/hydro2d/lagrangian/area_forces2d.hpp"
#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"

namespace ver::hydro2d {

namespace {

/// The first cell (in cell order) whose volume is not positive, on the threads' row chunks.
Failure2d check_volumes(Host2d& h, const std::vector<double>& v, const char* when) {
  const int nr = h.state.mesh.nr;
  for_row_chunks(h, h.state.mesh.nz, [&](int chunk, int j0, int j1) {
    for (int c = j0 * nr; c < j1 * nr; ++c)
      if (!(v[c] > 0.0)) {
        h.work.chunk_failures[chunk] = hydro::failure_at(
            -1, c, fmt::format("cell volume {:.3g} cm3 {} (tangled mesh)", v[c], when));
        return;
      }
  });
  return first_failure(h.work.chunk_failures);
}

/// The nodes' positions at r0 + f dt u for every node, on the threads' chunks of node rows,
/// u = (u_a + u_b) / 2 (the predictor: a = b = the start; the corrector: the start and the end).
void move_nodes(Host2d& h, double fdt, const std::vector<double>& ur_a,
                const std::vector<double>& uz_a, const std::vector<double>& ur_b,
                const std::vector<double>& uz_b) {
  State2d& s = h.state;
  const Work2d& w = h.work;
  const int per_row = s.mesh.nr + 1;
  for_row_chunks(h, s.mesh.nz + 1, [&](int, int j0, int j1) {
    for (int n = j0 * per_row; n < j1 * per_row; ++n) {
      s.r[n] = w.r0[n] + fdt * 0.5 * (ur_a[n] + ur_b[n]);
      s.z[n] = w.z0[n] + fdt * 0.5 * (uz_a[n] + uz_b[n]);
    }
  });
}

void cell_volumes(const Host2d& h, std::vector<double>& v) {
  const RzMesh& mesh = h.state.mesh;
  const State2d& s = h.state;
  for_row_chunks(h, mesh.nz, [&](int, int j0, int j1) {
    std::array<double, 4> qr, qz;
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < mesh.nr; ++i) {
        gather_quad(mesh.nr, i, j, s.r.data(), s.z.data(), qr, qz);
        v[mesh.cell(i, j)] = quad_gradient(mesh.geometry, qr, qz).volume;
      }
  });
}

/// Step 1 for the cells [c0, c1): each material's share of the cell at n + 1/2, its density
/// and its predicted energy.
Failure2d share_half(Host2d& h, int c0, int c1) {
  State2d& s = h.state;
  Work2d& w = h.work;
  const int nm = h.nmat();
  double vm[hydro::kMaxMaterials], pm[hydro::kMaxMaterials], km[hydro::kMaxMaterials];
  for (int c = c0; c < c1; ++c) {
    for (int k = 0; k < nm; ++k) {
      const hydro::MaterialField& f = s.mats[k];
      vm[k] = f.vol[c];
      pm[k] = f.p[c];
      km[k] = f.present(c) ? f.rho[c] * f.cs[c] * f.cs[c] : 0.0;
    }
    hydro::share_volume(nm, w.v0[c], w.v_half[c], vm, pm, km);
    for (int k = 0; k < nm; ++k) {
      const hydro::MaterialField& f = s.mats[k];
      MaterialWork2d& mw = w.mats[k];
      mw.vol_half[c] = f.present(c) ? vm[k] : 0.0;
      if (!f.present(c)) continue;
      if (!(vm[k] > 0.0)) {
        return hydro::failure_at(k, c, "material volume not positive in the predictor");
      }
      mw.rho_half[c] = f.mass[c] / vm[k];
      mw.e_half[c] = f.e[c] - f.p[c] * (vm[k] - f.vol[c]) / f.mass[c];
    }
  }
  return {};
}

/// Step 1 for the cells [c0, c1): the cells' pressure, density and sound speed at n + 1/2 from
/// the materials' EOS there.
void cells_half(Host2d& h, int c0, int c1) {
  State2d& s = h.state;
  Work2d& w = h.work;
  const int nm = h.nmat();
  for (int c = c0; c < c1; ++c) {
    double pv = 0.0, mass = 0.0, c2 = 0.0;
    for (int k = 0; k < nm; ++k) {
      const MaterialWork2d& mw = w.mats[k];
      if (!(mw.vol_half[c] > 0.0)) continue;
      pv += mw.p_half[c] * mw.vol_half[c];
      mass += s.mats[k].mass[c];
      c2 = std::max(c2, mw.cs_half[c] * mw.cs_half[c]);
    }
    w.p_cell[c] = pv / w.v_half[c];
    w.rho_cell[c] = mass / w.v_half[c];
    w.c_cell[c] = std::sqrt(c2);
  }
}

/// Step 1: the materials at n + 1/2 and the cells' pressure, density and sound speed there.
Failure2d predict(Host2d& h) {
  const int nr = h.state.mesh.nr, nz = h.state.mesh.nz;
  for_row_chunks(h, nz, [&](int chunk, int j0, int j1) {
    h.work.chunk_failures[chunk] = share_half(h, j0 * nr, j1 * nr);
  });
  if (Failure2d f = first_failure(h.work.chunk_failures); f.failed) return f;
  for (int k = 0; k < h.nmat(); ++k) find_row_runs(h.state.mats[k].vol, nr, h.work.mats[k].runs);
  if (Failure2d f = trial_eos2d(h); f.failed) return f;
  for_row_chunks(h, nz, [&](int, int j0, int j1) { cells_half(h, j0 * nr, j1 * nr); });
  return {};
}

/// Step 2: the nodes' forces, gathered from the corner forces of their (up to four) cells in a
/// fixed order.
void node_forces(Host2d& h) {
  const RzMesh& m = h.state.mesh;
  Work2d& w = h.work;
  for_row_chunks(h, m.nz + 1, [&](int, int j0, int j1) {
    // the cells (i - 1, j - 1), (i, j - 1), (i - 1, j), (i, j) and the node's corner in each
    static constexpr int kDi[4] = {-1, 0, -1, 0}, kDj[4] = {-1, -1, 0, 0};
    static constexpr int kCorner[4] = {2, 3, 1, 0};
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i <= m.nr; ++i) {
        double fr = 0.0, fz = 0.0;
        for (int q = 0; q < 4; ++q) {
          const int ci = i + kDi[q], cj = j + kDj[q];
          if (ci < 0 || ci >= m.nr || cj < 0 || cj >= m.nz) continue;
          const long base = 8L * m.cell(ci, cj) + 2 * kCorner[q];
          fr += w.fp[base] + w.fq[base] + w.fs[base];
          fz += w.fp[base + 1] + w.fq[base + 1] + w.fs[base + 1];
        }
        w.fr[m.node(i, j)] = fr;
        w.fz[m.node(i, j)] = fz;
      }
  });
}

}  // namespace

Failure2d lagrange_step(Host2d& h, double dt) {
  State2d& s = h.state;
  Work2d& w = h.work;
  const RzMesh& mesh = s.mesh;
  const int nn = mesh.nodes();
  hydro::BlockPool* pool = h.pool.get();
  copy_array2d(w.r0, s.r, pool);
  copy_array2d(w.z0, s.z, pool);
  copy_array2d(w.ur0, s.ur, pool);
  copy_array2d(w.uz0, s.uz, pool);
  cell_volumes(h, w.v0);
  for (int k = 0; k < h.nmat(); ++k) copy_array2d(w.mats[k].vol0, s.mats[k].vol, pool);
  cell_deviators(h);
  move_nodes(h, 0.5 * dt, w.ur0, w.uz0, w.ur0, w.uz0);
  cell_volumes(h, w.v_half);
  if (Failure2d f = check_volumes(h, w.v_half, "at the half step"); f.failed) return f;
  if (Failure2d f = predict(h); f.failed) return f;
  const ViscosityInput visc{s.r.data(),        s.z.data(),      w.ur0.data(),   w.uz0.data(),
                            w.rho_cell.data(), w.c_cell.data(), &h.setup.sides, &h.setup.control};
  for_row_chunks(h, mesh.nz, [&](int, int j0, int j1) {
    pressure_forces(mesh, j0, j1, s.r.data(), s.z.data(), w.p_cell.data(), w.fp.data(),
                    w.v_half.data());
    edge_viscosity(mesh, j0, j1, visc, w.fq.data(), s.q.data());
    if (w.deviators) {
      deviator_forces(mesh, j0, j1, s.r.data(), s.z.data(), w.s_cell.data(), w.fs.data(),
                      w.shape.data());
    } else {
      std::fill(w.fs.begin() + 8L * j0 * mesh.nr, w.fs.begin() + 8L * j1 * mesh.nr, 0.0);
    }
  });
  node_forces(h);
  w.node_mass.resize(static_cast<std::size_t>(nn));
  for_row_chunks(h, mesh.nz + 1,
                 [&](int, int j0, int j1) { node_mass_rows(s, j0, j1, w.node_mass.data()); });
  if (h.setup.control.area_weighted) {
    add_area_weighted_correction(h);
    node_forces(h);
  }
  s.balance.boundary_work += update_velocities(h, dt);
  move_nodes(h, dt, w.ur0, w.uz0, s.ur, s.uz);
  cell_volumes(h, w.v1);
  if (Failure2d f = check_volumes(h, w.v1, "after the move"); f.failed) return f;
  if (Failure2d f = update_materials(h, dt); f.failed) return f;
  if (Failure2d f = update_deviators2d(h, dt); f.failed) return f;
  return commit2d(h);
}

}  // namespace ver::hydro2d
