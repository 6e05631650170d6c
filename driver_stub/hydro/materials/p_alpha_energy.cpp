#include "driver_stub/hydro/materials/p_alpha_energy.hpp"

#include <string>
#include <utility>

namespace ver::hydro {

namespace {

CycleFailure failure(int k, int cell, std::string reason) {
  CycleFailure f;
  f.failed = true;
  f.material = k;
  f.cell = cell;
  f.reason = std::move(reason);
  return f;
}

}  // namespace

CycleFailure p_alpha_commit(Hydro& h, int k) {
  const Material& m = h.materials[k];
  MaterialField& f = h.state.mats[k];
  MaterialScratch& w = h.scratch[k];
  for (const Run& r : w.runs) {
    const int a = r.first;
    PAlphaCell failed;
    const int bad = m.palpha.model.eos_block(
        r.count, f.rho.data() + a, f.e.data() + a, f.p.data() + a,
        f.xv.data() + static_cast<long>(m.nxv()) * a, m.nxv(), ElasticRule::kPath, true,
        w.p_star.data() + a, w.T_star.data() + a, w.cs_star.data() + a, w.dpde.data() + a, &failed);
    if (bad >= 0) return failure(k, a + bad, describe(failed));
  }
  return {};
}

}  // namespace ver::hydro
