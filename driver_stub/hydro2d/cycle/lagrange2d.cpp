#include "driver_stub/hydro2d/cycle/lagrange2d.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "driver_stub/hydro/cycle/volume_share.hpp"
#include "driver_stub/hydro2d/cycle/boundary2d.hpp"
#include "driver_stub/hydro2d/cycle/energy2d.hpp"
#include "driver_stub/hydro2d/cycle/forces2d.hpp"
#include "driver_stub/hydro2d/cycle/node_mass2d.hpp"
#include "driver_stub/hydro2d/cycle/runs2d.hpp"
#include "driver_stub/hydro2d/cycle/thermo2d.hpp"
#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"

namespace ver::hydro2d {

namespace {

Failure2d check_volumes(const std::vector<double>& v, const char* when) {
  for (std::size_t c = 0; c < v.size(); ++c)
    if (!(v[c] > 0.0)) {
      Failure2d f;
      f.failed = true;
      f.cell = static_cast<int>(c);
      f.reason = fmt::format("cell volume {:.3g} cm3 {} (tangled mesh)", v[c], when);
      return f;
    }
  return {};
}

void cell_volumes(const RzMesh& mesh, const State2d& s, std::vector<double>& v) {
  std::array<double, 4> qr, qz;
  for (int j = 0; j < mesh.nz; ++j)
    for (int i = 0; i < mesh.nr; ++i) {
      gather_quad(mesh.nr, i, j, s.r.data(), s.z.data(), qr, qz);
      v[mesh.cell(i, j)] = quad_gradient(mesh.geometry, qr, qz).volume;
    }
}

/// Step 1: the materials at n + 1/2 and the cells' pressure, density and sound speed there.
Failure2d predict(Host2d& h) {
  State2d& s = h.state;
  Work2d& w = h.work;
  const int nm = h.nmat(), nc = s.mesh.cells();
  double vm[hydro::kMaxMaterials], pm[hydro::kMaxMaterials], km[hydro::kMaxMaterials];
  for (int c = 0; c < nc; ++c) {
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
        Failure2d fail;
        fail.failed = true;
        fail.cell = c;
        fail.material = k;
        fail.reason = "material volume not positive in the predictor";
        return fail;
      }
      mw.rho_half[c] = f.mass[c] / vm[k];
      mw.e_half[c] = f.e[c] - f.p[c] * (vm[k] - f.vol[c]) / f.mass[c];
    }
  }
  for (int k = 0; k < nm; ++k) {
    MaterialWork2d& mw = w.mats[k];
    find_row_runs(s.mats[k].vol, s.mesh.nr, mw.runs);
    const Eos2dOut out{mw.p_half.data(), mw.T_half.data(), mw.cs_half.data(), mw.dpde.data()};
    if (Failure2d fail = eos_runs(h, k, mw.runs, mw.rho_half.data(), mw.e_half.data(), out);
        fail.failed)
      return fail;
  }
  for (int c = 0; c < nc; ++c) {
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
  return {};
}

/// Step 2: the nodes' forces, the sum of the cells' corner forces.
void node_forces(Host2d& h) {
  const RzMesh& m = h.state.mesh;
  Work2d& w = h.work;
  std::fill(w.fr.begin(), w.fr.end(), 0.0);
  std::fill(w.fz.begin(), w.fz.end(), 0.0);
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const int c = m.cell(i, j);
      const std::array<int, 4> nodes = quad_nodes(m.nr, i, j);
      const double* fp = w.fp.data() + 8L * c;
      const double* fq = w.fq.data() + 8L * c;
      for (int k = 0; k < 4; ++k) {
        w.fr[nodes[k]] += fp[2 * k] + fq[2 * k];
        w.fz[nodes[k]] += fp[2 * k + 1] + fq[2 * k + 1];
      }
    }
}

}  // namespace

Failure2d lagrange_step(Host2d& h, double dt) {
  State2d& s = h.state;
  Work2d& w = h.work;
  const RzMesh& mesh = s.mesh;
  const int nn = mesh.nodes();
  w.r0 = s.r;
  w.z0 = s.z;
  w.ur0 = s.ur;
  w.uz0 = s.uz;
  cell_volumes(mesh, s, w.v0);
  for (int n = 0; n < nn; ++n) {
    s.r[n] = w.r0[n] + 0.5 * dt * w.ur0[n];
    s.z[n] = w.z0[n] + 0.5 * dt * w.uz0[n];
  }
  cell_volumes(mesh, s, w.v_half);
  if (Failure2d f = check_volumes(w.v_half, "at the half step"); f.failed) return f;
  if (Failure2d f = predict(h); f.failed) return f;
  pressure_forces(mesh, s.r.data(), s.z.data(), w.p_cell.data(), w.fp.data(), w.v_half.data());
  const ViscosityInput visc{s.r.data(),        s.z.data(),      w.ur0.data(),   w.uz0.data(),
                            w.rho_cell.data(), w.c_cell.data(), &h.setup.sides, &h.setup.control};
  edge_viscosity(mesh, visc, w.fq.data(), s.q.data());
  node_forces(h);
  node_masses(s, w.node_mass);
  s.balance.boundary_work += update_velocities(h, dt);
  for (int n = 0; n < nn; ++n) {
    s.r[n] = w.r0[n] + dt * 0.5 * (w.ur0[n] + s.ur[n]);
    s.z[n] = w.z0[n] + dt * 0.5 * (w.uz0[n] + s.uz[n]);
  }
  cell_volumes(mesh, s, w.v1);
  if (Failure2d f = check_volumes(w.v1, "after the move"); f.failed) return f;
  return update_materials(h, dt);
}

}  // namespace ver::hydro2d
