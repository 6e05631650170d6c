#include "driver_stub/hydro/cycle/energy.hpp"

#include "driver_stub/hydro/cycle/material_calls.hpp"
#include "driver_stub/hydro/cycle/thermo.hpp"

namespace ver::hydro {

CycleFailure update_energy(Hydro& h) {
  const bool centred = h.deck.control.energy == EnergyForm::kCentred;
  const State& s = h.state;
  h.work_materials.assign(static_cast<std::size_t>(s.cells), 0.0);
  for (int k = 0; k < h.nmat(); ++k) {
    MaterialField& f = h.state.mats[k];
    MaterialScratch& w = h.scratch[k];
    for (const Run& r : w.runs) {
      for (int j = r.first; j < r.first + r.count; ++j) {
        const double dv = (w.vol_new[j] - f.vol[j]) / f.mass[j];
        const double s_half = 0.5 * (w.s_old[6 * j] + f.s[6 * j]);
        const double q_half = 0.5 * (s.q[j] + h.q_new[j]);
        w.e_star[j] = f.e[j] + (s_half - f.p[j] - q_half) * dv;
      }
    }
    if (centred) {
      if (CycleFailure fail = swap_runs(h, k); fail.failed) return fail;  // EOS copy at n+1
      for (const Run& r : w.runs) {
        const int a = r.first;
        const EosOut out{w.p_star.data() + a, w.T_star.data() + a, w.cs_star.data() + a,
                         w.dpde.data() + a};
        if (CycleFailure fail =
                eos_energy(h, k, a, r.count, w.rho_new.data() + a, w.e_star.data() + a, out);
            fail.failed)
          return fail;
        for (int j = a; j < a + r.count; ++j) {
          const double dv = (w.vol_new[j] - f.vol[j]) / f.mass[j];
          const double denom = 1.0 + 0.5 * w.dpde[j] * dv;
          if (denom > 0.5) w.e_star[j] -= 0.5 * (w.p_star[j] - f.p[j]) * dv / denom;
        }
      }
    }
    for (const Run& r : w.runs)
      for (int j = r.first; j < r.first + r.count; ++j) {
        h.work_materials[j] += f.mass[j] * (w.e_star[j] - f.e[j]);
        f.vol[j] = w.vol_new[j];
        f.rho[j] = w.rho_new[j];
        f.e[j] = w.e_star[j];
      }
    // the material's own step to n+1 at the new (rho, e) (P-alpha: alpha)
    const HostMaterial& m = *h.materials[k].model;
    BlockCalls c = calls_of(h, k);
    for (const Run& r : w.runs) {
      const int a = r.first;
      const EosIo io{f.rho.data() + a,    f.e.data() + a,       w.p_star.data() + a,
                     w.T_star.data() + a, w.cs_star.data() + a, w.dpde.data() + a};
      if (CycleFailure fail = cycle_failure(m.commit(span_of(h, k, r), io, c), k, a); fail.failed)
        return fail;
    }
  }
  return {};
}

}  // namespace ver::hydro
