#include "driver_stub/hydro/cycle/thermo.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace ver::hydro {

namespace {

CycleFailure from_hook(const HookResult& r, int first, int k, std::string_view hook) {
  CycleFailure f;
  f.failed = true;
  f.material = k;
  f.cell = r.cell >= 0 ? first + r.cell : first;
  f.reason = fmt::format("{} IERR {} (cell status {}){}{}", hook, r.ierr, r.status,
                         r.message.empty() ? "" : ": ", r.message);
  return f;
}

CycleFailure host_eos_failure(const Hydro& h, int k, int cell, const double* rho, const double* e,
                              int first) {
  CycleFailure f;
  f.failed = true;
  f.material = k;
  f.cell = cell;
  f.reason = fmt::format("{} EOS out of range at rho = {:.6g} g/cm3, e = {:.6g} erg/g",
                         h.materials[k].name, rho[cell - first], e[cell - first]);
  return f;
}

CycleFailure p_alpha_failure(int k, int cell, const PAlphaCell& c) {
  CycleFailure f;
  f.failed = true;
  f.material = k;
  f.cell = cell;
  f.reason = describe(c);
  return f;
}

void count_iterations(Hydro& h, const int* nit, int n, int stride) {
  Counters& c = h.state.counters;
  for (int i = 0; i < n * stride; ++i) {
    c.newton_iterations += nit[i];
    c.newton_max = std::max<long>(c.newton_max, nit[i]);
  }
}

}  // namespace

CycleFailure eos_energy(Hydro& h, int k, int first, int n, const double* rho, const double* e,
                        const EosOut& out) {
  const Material& m = h.materials[k];
  MaterialScratch& w = h.scratch[k];
  int bad = -1;
  switch (m.eos) {
    case EosKind::kMieGruneisen: {
      const ScopedClock clock(h.clocks.eos[k], n);
      bad = m.mg.energy_block(n, rho, e, out.p, out.T, out.cs, out.dpde);
      break;
    }
    case EosKind::kIdealGas: {
      const ScopedClock clock(h.clocks.eos[k], n);
      bad = m.gas.energy_block(n, rho, e, out.p, out.T, out.cs, out.dpde);
      break;
    }
    case EosKind::kPAlpha: {  // the Lagrangian step's state: alpha along its path from (alpha, p)
      const ScopedClock clock(h.clocks.eos[k], n);
      MaterialField& f = h.state.mats[k];
      PAlphaCell failed;
      bad = m.palpha.model.eos_block(
          n, rho, e, f.p.data() + first, f.xv.data() + static_cast<long>(m.nxv()) * first, m.nxv(),
          ElasticRule::kPath, false, out.p, out.T, out.cs, out.dpde, &failed);
      if (bad >= 0) return p_alpha_failure(k, first + bad, failed);
      return {};
    }
    case EosKind::kVer: {
      const double* xv = h.state.mats[k].xv.data() + static_cast<long>(VerModel::kNx) * first;
      const EosArrays a{out.p,
                        out.T,
                        out.cs,
                        w.dpdr.data() + first,
                        w.dpdt.data() + first,
                        w.dedr.data() + first,
                        w.dedt.data() + first,
                        w.S.data() + first,
                        w.ist.data() + first,
                        w.nit.data() + first};
      const HookResult r = m.ver.eos_energy(n, h.nblk(), xv, rho, e, a);
      h.state.counters.hook_calls += (n + h.nblk() - 1) / h.nblk();
      h.state.counters.hook_cells += n;
      if (!r.ok()) return from_hook(r, first, k, "EOSVEV");
      count_iterations(h, a.nit, n, 1);
      for (int i = 0; i < n; ++i) {
        const double dedt = a.dedt[i];
        out.dpde[i] = dedt > 0.0 ? a.dpdt[i] / dedt : 0.0;
      }
      return {};
    }
  }
  if (bad >= 0) return host_eos_failure(h, k, first + bad, rho, e, first);
  return {};
}

CycleFailure swap_runs(Hydro& h, int k) {
  const Material& m = h.materials[k];
  if (m.eos != EosKind::kVer) return {};
  MaterialField& f = h.state.mats[k];
  for (const Run& r : h.scratch[k].runs) {
    const HookResult res =
        m.ver.swap(r.count, h.nblk(), f.xv.data() + static_cast<long>(VerModel::kNx) * r.first);
    h.state.counters.hook_calls += (r.count + h.nblk() - 1) / h.nblk();
    if (!res.ok()) return from_hook(res, r.first, k, "VERSWP");
  }
  return {};
}

CycleFailure finish_thermo(Hydro& h) {
  for (int k = 0; k < h.nmat(); ++k) {
    MaterialField& f = h.state.mats[k];
    MaterialScratch& w = h.scratch[k];
    const Material& m = h.materials[k];
    find_runs(f.vol, w.runs);
    if (CycleFailure fail = swap_runs(h, k); fail.failed) return fail;
    for (const Run& r : w.runs) {
      const int a = r.first;
      const EosOut out{f.p.data() + a, f.T.data() + a, f.cs.data() + a, w.dpde.data() + a};
      if (m.eos == EosKind::kPAlpha) {  // alpha frozen but for the crush curve; stored
        const ScopedClock clock(h.clocks.eos[k], r.count);
        PAlphaCell failed;
        const int bad = m.palpha.model.eos_block(r.count, f.rho.data() + a, f.e.data() + a, nullptr,
                                                 f.xv.data() + static_cast<long>(m.nxv()) * a,
                                                 m.nxv(), ElasticRule::kFrozen, true, out.p, out.T,
                                                 out.cs, out.dpde, &failed);
        if (bad >= 0) return p_alpha_failure(k, a + bad, failed);
      } else if (CycleFailure fail =
                     eos_energy(h, k, a, r.count, f.rho.data() + a, f.e.data() + a, out);
                 fail.failed) {
        return fail;
      }
      if (m.eos == EosKind::kVer) {
        const HookResult res = m.ver.store(r.count, h.nblk(), f.rho.data() + a, w.S.data() + a,
                                           f.xv.data() + static_cast<long>(VerModel::kNx) * a);
        h.state.counters.hook_calls += (r.count + h.nblk() - 1) / h.nblk();
        if (!res.ok()) return from_hook(res, a, k, "VERSTO");
      } else {
        const bool sg = m.strength == StrengthKind::kSteinbergGuinan;
        const bool vm = m.strength == StrengthKind::kVonMises;
        if (sg) {
          const ScopedClock clock(h.clocks.strength[k], 0);  // cells counted by the update
          m.sg.shear_block(r.count, f.rho.data() + a, f.p.data() + a, f.T.data() + a,
                           w.shear.data() + a);
        }
        if (vm) {
          const ScopedClock clock(h.clocks.strength[k], 0);  // cells counted by the update
          m.palpha.strength.shear_block(r.count, f.xv.data() + static_cast<long>(m.nxv()) * a,
                                        m.nxv(), w.shear.data() + a);
        }
        for (int j = a; j < a + r.count; ++j)
          f.usm[j] = f.rho[j] * f.cs[j] * f.cs[j] + (sg || vm ? 4.0 / 3.0 * w.shear[j] : 0.0);
      }
    }
  }
  return {};
}

}  // namespace ver::hydro
