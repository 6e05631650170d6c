#include "driver_stub/hydro/cycle/constitutive.hpp"

#include <algorithm>

#include "driver_stub/hydro/cycle/material_calls.hpp"

namespace ver::hydro {

CycleFailure update_strength(Hydro& h, double dt) {
  for (int k = 0; k < h.nmat(); ++k) {
    const HostMaterial& m = *h.materials[k].model;
    MaterialField& f = h.state.mats[k];
    MaterialScratch& w = h.scratch[k];
    find_runs(f.vol, w.runs);
    BlockCalls c = calls_of(h, k);
    for (const Run& r : w.runs) {
      const int a = r.first;
      std::copy(f.s.begin() + 6L * a, f.s.begin() + 6L * (a + r.count), w.s_old.begin() + 6L * a);
      if (CycleFailure fail = cycle_failure(m.update_strength(span_of(h, k, r), dt, c), k, a);
          fail.failed)
        return fail;
    }
  }
  return {};
}

}  // namespace ver::hydro
