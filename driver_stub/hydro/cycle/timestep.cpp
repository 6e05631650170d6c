#include "driver_stub/hydro/cycle/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "driver_stub/hydro/cycle/step_limits.hpp"

namespace ver::hydro {

TimeStep choose_dt(const Hydro& h, double t_target) {
  const State& s = h.state;
  const Control& c = h.deck.control;
  const bool eulerian = c.mode == Mode::kEulerian;
  TimeStep best;
  best.dt = std::numeric_limits<double>::infinity();
  const char* reason = "";  // copied into best.reason once, after the cells (no string work in
                            // the loop)
  for (int j = 0; j < s.cells; ++j) {
    double c2 = 0.0;
    int fastest = -1;
    for (int k = 0; k < h.nmat(); ++k) {
      const MaterialField& f = s.mats[k];
      if (!f.present(j) || !(f.rho[j] > 0.0)) continue;
      const double ck = std::max(f.cs[j] * f.cs[j], f.usm[j] / f.rho[j]);
      if (ck > c2 || fastest < 0) {
        c2 = std::max(ck, c2);
        fastest = k;
      }
    }
    if (fastest < 0) continue;  // void
    const double dx = s.x[j + 1] - s.x[j];
    const double du = s.u[j + 1] - s.u[j];
    const double cc = std::sqrt(c2);
    const double b = du < 0.0 ? c.q_quad * -du + c.q_lin * cc : 0.0;
    const double adv = eulerian ? std::max(std::abs(s.u[j]), std::abs(s.u[j + 1])) : 0.0;
    const double rate = b + std::sqrt(b * b + c2) + adv;
    if (!(rate > 0.0)) continue;
    const double dt = c.cfl * dx / rate;
    if (dt < best.dt) {
      best.dt = dt;
      best.cell = j;
      best.material = fastest;
      const double visc = b + std::sqrt(b * b + c2) - cc;
      reason = adv > std::max(cc, visc) ? "advection" : visc > cc ? "viscosity" : "sound speed";
    }
    // the cell's volume changes by at most dv_max in one step (as the 2D host's dv_max): more
    // steps where the material is compressed fast, i.e. through a front (docs/host.md 9.4)
    if (std::abs(du) > 0.0 && c.dv_max * dx < best.dt * std::abs(du)) {
      best.dt = c.dv_max * dx / std::abs(du);
      best.cell = j;
      best.material = fastest;
      reason = "volume";
    }
  }
  limit_step(best.dt, reason, {s.dt_prev, c.dt_growth, c.dt_initial, c.dt_max, t_target - s.t});
  best.reason = reason;
  return best;
}

}  // namespace ver::hydro
