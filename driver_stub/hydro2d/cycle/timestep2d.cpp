#include "driver_stub/hydro2d/cycle/timestep2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "driver_stub/hydro/cycle/step_limits.hpp"
#include "driver_stub/hydro2d/cycle/rows2d.hpp"
#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"
#include "driver_stub/hydro2d/remap/trace_discard.hpp"

namespace ver::hydro2d {

namespace {

/// The smallest step of rows [j0, j1) and its cell: the first cell (in cell order) that gives
/// it, as one pass over the mesh would find.
Step2d rows_dt(const Host2d& h, int j0, int j1) {
  const State2d& s = h.state;
  const RzMesh& m = s.mesh;
  const Control2d& ctl = h.setup.control;
  Step2d best;
  best.dt = std::numeric_limits<double>::infinity();
  std::array<double, 4> qr, qz, vr, vz;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const int c = m.cell(i, j);
      double c2 = 0.0, cell_mass = 0.0;
      bool filled = false;
      // Eulerian mode: a trace below the remap's mass fraction (Control2d::mf_min) sets no
      // step (the remap discards it: only a set-up's can be left)
      const double mf_min = ctl.eulerian ? ctl.mf_min : 0.0;
      if (mf_min > 0.0)
        for (const auto& f : s.mats)
          if (f.present(c)) cell_mass += f.mass[c];
      for (const auto& f : s.mats) {
        if (!f.present(c) || !(f.rho[c] > 0.0)) continue;
        if (is_trace(f.mass[c], cell_mass, mf_min)) continue;
        filled = true;
        c2 = std::max({c2, f.cs[c] * f.cs[c], f.usm[c] / f.rho[c]});
      }
      if (!filled) continue;
      gather_quad(m.nr, i, j, s.r.data(), s.z.data(), qr, qz);
      gather_quad(m.nr, i, j, s.ur.data(), s.uz.data(), vr, vz);
      double length = std::numeric_limits<double>::infinity(), du = 0.0, adv = 0.0;
      for (int k = 0; k < 4; ++k) {
        const int b = (k + 1) % 4;
        const double dr = qr[b] - qr[k], dz = qz[b] - qz[k];
        const double dur = vr[b] - vr[k], duz = vz[b] - vz[k];
        length = std::min(length, std::hypot(dr, dz));
        if (dur * dr + duz * dz < 0.0) du = std::max(du, std::hypot(dur, duz));
        // Eulerian mode: the remap needs every moved cell to overlap its fixed cell
        if (ctl.eulerian) adv = std::max(adv, std::hypot(vr[k], vz[k]));
      }
      const double cc = std::sqrt(c2);
      const double b = du > 0.0 ? ctl.q_quad * du + ctl.q_lin * cc : 0.0;
      const double wave = b + std::sqrt(b * b + c2);
      const double rate = wave + adv;
      if (rate > 0.0) {
        const double dt = ctl.cfl * length / rate;
        if (dt < best.dt) {
          best.dt = dt;
          best.cell = c;
          best.reason = adv > std::max(cc, wave - cc) ? "advection"
                        : wave - cc > cc              ? "viscosity"
                                                      : "sound speed";
        }
      }
      const QuadGradient g = quad_gradient(m.geometry, qr, qz);
      double dvdt = 0.0;
      for (int k = 0; k < 4; ++k) dvdt += g.dr[k] * vr[k] + g.dz[k] * vz[k];
      if (std::abs(dvdt) > 0.0) {
        const double dt = ctl.dv_max * g.volume / std::abs(dvdt);
        if (dt < best.dt) {
          best.dt = dt;
          best.cell = c;
          best.reason = "volume";
        }
      }
    }
  return best;
}

}  // namespace

Step2d choose_dt2d(const Host2d& h, double t_target) {
  const State2d& s = h.state;
  const Control2d& ctl = h.setup.control;
  std::vector<Step2d> chunks(static_cast<std::size_t>(row_chunks(s.mesh.nz)));
  for_row_chunks(h, s.mesh.nz, [&](int k, int j0, int j1) { chunks[k] = rows_dt(h, j0, j1); });
  Step2d best = chunks.front();
  for (const Step2d& c : chunks)  // in chunk order: the first smallest, as one pass
    if (c.dt < best.dt) best = c;
  hydro::limit_step(best.dt, best.reason,
                    {s.dt_prev, ctl.dt_growth, ctl.dt_initial, ctl.dt_max, t_target - s.t});
  return best;
}

}  // namespace ver::hydro2d
