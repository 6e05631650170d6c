#include "driver_stub/hydro/cycle/thermo.hpp"

#include "driver_stub/hydro/cycle/material_calls.hpp"

namespace ver::hydro {

CycleFailure eos_energy(Hydro& h, int k, int first, int n, const double* rho, const double* e,
                        const EosOut& out) {
  BlockCalls c = calls_of(h, k);
  const EosIo io{rho, e, out.p, out.T, out.cs, out.dpde};
  return cycle_failure(h.materials[k].model->eos(EosStage::kTrial, span_of(h, k, first, n), io, c),
                       k, first);
}

CycleFailure swap_runs(Hydro& h, int k) {
  const HostMaterial& m = *h.materials[k].model;
  BlockCalls c = calls_of(h, k);
  for (const Run& r : h.scratch[k].runs)
    if (CycleFailure f = cycle_failure(m.prepare(span_of(h, k, r), c), k, r.first); f.failed)
      return f;
  return {};
}

CycleFailure finish_thermo(Hydro& h) {
  for (int k = 0; k < h.nmat(); ++k) {
    MaterialField& f = h.state.mats[k];
    MaterialScratch& w = h.scratch[k];
    const HostMaterial& m = *h.materials[k].model;
    find_runs(f.vol, w.runs);
    if (CycleFailure fail = swap_runs(h, k); fail.failed) return fail;
    BlockCalls c = calls_of(h, k);
    for (const Run& r : w.runs) {
      const MaterialSpan b = span_of(h, k, r);
      const EosIo io{b.rho, b.e, b.p, b.T, b.cs, b.dpde};
      if (CycleFailure fail = cycle_failure(m.eos(EosStage::kFinal, b, io, c), k, r.first);
          fail.failed)
        return fail;
      if (CycleFailure fail = cycle_failure(m.finish(b, c), k, r.first); fail.failed) return fail;
    }
  }
  return {};
}

}  // namespace ver::hydro
