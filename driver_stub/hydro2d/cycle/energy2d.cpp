#include "driver_stub/hydro2d/cycle/energy2d.hpp"

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/cycle/volume_share.hpp"
#include "driver_stub/hydro2d/cycle/forces2d.hpp"
#include "driver_stub/hydro2d/cycle/rows2d.hpp"
#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"

namespace ver::hydro2d {

namespace {

/// A negative energy this small against the cell's energies is round-off (in cold gas, the
/// viscous work of velocity noise): it is set to zero and the balance records the energy added.
constexpr double kRoundOff = 1e-12;

/// dt sum_k f_k . (u_k(n) + u_k(n+1)) / 2 of a cell's eight corner force components.
double corner_work(const double* f, const std::array<int, 4>& nodes, const Work2d& w,
                   const State2d& s, double dt) {
  double work = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int n = nodes[k];
    work += f[2 * k] * 0.5 * (w.ur0[n] + s.ur[n]) + f[2 * k + 1] * 0.5 * (w.uz0[n] + s.uz[n]);
  }
  return dt * work;
}

/// update_materials on rows [j0, j1); the energy the round-off floor adds into `removed`.
Failure2d update_rows(Host2d& h, double dt, int j0, int j1, double& removed) {
  State2d& s = h.state;
  Work2d& w = h.work;
  const RzMesh& m = s.mesh;
  const int nm = h.nmat();
  double vm[hydro::kMaxMaterials], pm[hydro::kMaxMaterials], km[hydro::kMaxMaterials];
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const int c = m.cell(i, j);
      const std::array<int, 4> nodes = quad_nodes(m.nr, i, j);
      const double work_p = corner_work(w.fp.data() + 8L * c, nodes, w, s, dt);
      const double heat = -corner_work(w.fq.data() + 8L * c, nodes, w, s, dt);
      double mass = 0.0;
      for (int k = 0; k < nm; ++k) {
        const hydro::MaterialField& f = s.mats[k];
        vm[k] = f.vol[c];
        pm[k] = f.p[c];
        km[k] = f.present(c) ? f.rho[c] * f.cs[c] * f.cs[c] : 0.0;
        mass += f.mass[c];
      }
      hydro::share_volume(nm, w.v0[c], w.v1[c], vm, pm, km);
      double assigned = 0.0;
      for (int k = 0; k < nm; ++k) {
        const hydro::MaterialField& f = s.mats[k];
        if (!f.present(c)) continue;
        if (!(vm[k] > 0.0)) {
          return hydro::failure_at(k, c, "material volume not positive after the move");
        }
        assigned -= w.mats[k].p_half[c] * (vm[k] - f.vol[c]);
      }
      const double remainder = -work_p - assigned;
      // the deviator's work: each material its own part (its share of the cell's mean
      // deviator), the round-off rest by mass
      double dev_part[hydro::kMaxMaterials] = {};
      double dev_remainder = 0.0;
      if (w.deviators) {
        double f8[8];
        dev_remainder = -corner_work(w.fs.data() + 8L * c, nodes, w, s, dt);
        for (int k = 0; k < nm; ++k) {
          const hydro::MaterialField& f = s.mats[k];
          if (!f.present(c)) continue;
          deviator_corners(w.shape[c], f.s.data() + 6L * c, f8);
          dev_part[k] = -f.vol[c] / w.v0[c] * corner_work(f8, nodes, w, s, dt);
          dev_remainder -= dev_part[k];
        }
      }
      double kinetic = 0.0;  // the largest specific kinetic energy of the cell's nodes
      for (int n : nodes) {
        const double mr = 0.5 * (w.ur0[n] + s.ur[n]), mz = 0.5 * (w.uz0[n] + s.uz[n]);
        kinetic = std::max(kinetic, 0.5 * (mr * mr + mz * mz));
      }
      // each material's own work and its heat; the rest (the cell's work beyond its
      // materials' p dV, the deviator's round-off) by mass, or, when it takes energy, from the
      // materials in proportion to their internal energy: a material without energy (a cold
      // gas left in the products, e = 0) cannot pay a share that does not shrink with its mass
      // or the step. The heat by mass: the edge viscosity is the cell's density's, each
      // material's part of it its partial density's, under the cell's strain; by the share of
      // the compression a zero-mass trace, which takes the whole compression by the sharing
      // rule's V/K, took the whole heat (1e28 erg/g in the buried-charge scene, issue 18)
      double own[hydro::kMaxMaterials] = {}, share[hydro::kMaxMaterials] = {};
      double held = 0.0;
      for (int k = 0; k < nm; ++k) {
        const hydro::MaterialField& f = s.mats[k];
        if (!f.present(c)) continue;
        const double dv = vm[k] - f.vol[c];
        own[k] = -w.mats[k].p_half[c] * dv + heat * (f.mass[c] / mass) + dev_part[k];
        share[k] = std::max(f.mass[c] * f.e[c] + own[k], 0.0);
        held += share[k];
      }
      const double rest = remainder + dev_remainder;
      const bool by_energy = rest < 0.0 && held > 0.0;
      for (int k = 0; k < nm; ++k) {
        hydro::MaterialField& f = s.mats[k];
        if (!f.present(c)) continue;
        const double de = own[k] + rest * (by_energy ? share[k] / held : f.mass[c] / mass);
        double e = f.e[c] + de / f.mass[c];
        if (e < 0.0 &&
            -e <= kRoundOff * std::max({std::abs(f.e[c]), std::abs(de / f.mass[c]), kinetic})) {
          removed += e * f.mass[c];  // the energy the floor adds
          e = 0.0;
        }
        f.e[c] = e;
        f.vol[c] = vm[k];
        f.rho[c] = f.mass[c] / vm[k];
      }
    }
  return {};
}

}  // namespace

Failure2d update_materials(Host2d& h, double dt) {
  Work2d& w = h.work;
  for_row_chunks(h, h.state.mesh.nz, [&](int chunk, int j0, int j1) {
    w.chunk_removed[chunk] = 0.0;
    w.chunk_failures[chunk] = update_rows(h, dt, j0, j1, w.chunk_removed[chunk]);
  });
  for (double removed : w.chunk_removed) h.state.balance.energy_removed += removed;
  return first_failure(w.chunk_failures);
}

}  // namespace ver::hydro2d
