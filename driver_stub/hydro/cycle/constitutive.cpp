#include "driver_stub/hydro/cycle/constitutive.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace ver::hydro {

CycleFailure update_strength(Hydro& h, double dt) {
  Counters& counters = h.state.counters;
  for (int k = 0; k < h.nmat(); ++k) {
    const Material& m = h.materials[k];
    MaterialField& f = h.state.mats[k];
    MaterialScratch& w = h.scratch[k];
    find_runs(f.vol, w.runs);
    for (const Run& r : w.runs) {
      const int a = r.first;
      std::copy(f.s.begin() + 6L * a, f.s.begin() + 6L * (a + r.count), w.s_old.begin() + 6L * a);
      double* xv = f.xv.data() + static_cast<long>(m.nxv()) * a;
      switch (m.strength) {
        case StrengthKind::kVer: {
          const HookResult res = m.ver.lagrangian(
              r.count, h.nblk(), dt, w.rho_new.data() + a, f.p.data() + a, w.d.data() + 6L * a,
              f.s.data() + 6L * a, xv, f.usm.data() + a, w.ist.data() + a, w.nit.data() + 3L * a);
          counters.hook_calls += (r.count + h.nblk() - 1) / h.nblk();
          counters.hook_cells += r.count;
          if (!res.ok()) {
            CycleFailure fail;
            fail.failed = true;
            fail.material = k;
            fail.cell = a + std::max(res.cell, 0);
            fail.reason = fmt::format("VERDRV IERR {} (cell status {}){}{}", res.ierr, res.status,
                                      res.message.empty() ? "" : ": ", res.message);
            return fail;
          }
          for (int i = 3 * a; i < 3 * (a + r.count); ++i) {
            counters.newton_iterations += w.nit[i];
            counters.newton_max = std::max<long>(counters.newton_max, w.nit[i]);
          }
          break;
        }
        case StrengthKind::kSteinbergGuinan: {
          const ScopedClock clock(h.clocks.strength[k], r.count);
          m.sg.update_block(r.count, dt, w.rho_new.data() + a, f.p.data() + a, f.T.data() + a,
                            w.d.data() + 6L * a, f.s.data() + 6L * a, xv, m.nxv(),
                            w.shear.data() + a);
          break;
        }
        case StrengthKind::kVonMises: {  // P-alpha: G, Y scaled by 1/alpha at the step's start
          const ScopedClock clock(h.clocks.strength[k], r.count);
          m.palpha.strength.update_block(r.count, dt, xv, m.nxv(), w.d.data() + 6L * a,
                                         f.s.data() + 6L * a, w.shear.data() + a);
          break;
        }
        case StrengthKind::kNone:
          break;
      }
    }
  }
  return {};
}

}  // namespace ver::hydro
