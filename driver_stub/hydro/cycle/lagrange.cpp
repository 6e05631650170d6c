#include "driver_stub/hydro/cycle/lagrange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/cycle/volume_share.hpp"

namespace ver::hydro {

CycleFailure lagrange_move(Hydro& h, double dt) {
  State& s = h.state;
  const Control& c = h.deck.control;
  const int n = s.cells, nm = h.nmat();
  for (int j = 0; j < n; ++j) h.v_old[j] = s.x[j + 1] - s.x[j];
  for (int i = 0; i <= n; ++i) s.x[i] += dt * s.u[i];
  double vm[kMaxMaterials], pm[kMaxMaterials], km[kMaxMaterials];
  for (int j = 0; j < n; ++j) {
    const double v = s.x[j + 1] - s.x[j];
    h.v_new[j] = v;
    if (!(v > 0.0)) {
      return failure_at(-1, j,
                        fmt::format("cell volume {:.3g} cm after the move (tangled mesh)", v));
    }
    double mass = 0.0, c_max = 0.0;
    for (int k = 0; k < nm; ++k) {
      const MaterialField& f = s.mats[k];
      vm[k] = f.vol[j];
      pm[k] = f.p[j];
      km[k] = 0.0;
      if (!f.present(j)) continue;
      mass += f.mass[j];
      km[k] = f.rho[j] * f.cs[j] * f.cs[j];
      c_max = std::max(c_max, std::sqrt(std::max(f.usm[j] / f.rho[j], f.cs[j] * f.cs[j])));
    }
    const double du = s.u[j + 1] - s.u[j];
    const double rho_half = mass / (0.5 * (h.v_old[j] + v));
    h.q_new[j] = du < 0.0 ? rho_half * (c.q_quad * du * du - c.q_lin * c_max * du) : 0.0;
    share_volume(nm, h.v_old[j], v, vm, pm, km);
    for (int k = 0; k < nm; ++k) {
      const MaterialField& f = s.mats[k];
      MaterialScratch& w = h.scratch[k];
      double* d = w.d.data() + 6L * j;
      if (!f.present(j)) {
        w.vol_new[j] = 0.0;
        w.rho_new[j] = 0.0;
        for (int r = 0; r < 6; ++r) d[r] = 0.0;
        continue;
      }
      if (!(vm[k] > 0.0)) {
        return failure_at(k, j, "material volume not positive after the move");
      }
      w.vol_new[j] = vm[k];
      w.rho_new[j] = f.mass[j] / vm[k];
      d[0] = (vm[k] - f.vol[j]) / (dt * 0.5 * (vm[k] + f.vol[j]));
      for (int r = 1; r < 6; ++r) d[r] = 0.0;
    }
  }
  return {};
}

}  // namespace ver::hydro
