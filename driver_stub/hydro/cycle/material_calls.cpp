#include "driver_stub/hydro/cycle/material_calls.hpp"

namespace ver::hydro {

MaterialSpan span_of(Hydro& h, int k, int first, int n) {
  MaterialField& f = h.state.mats[k];
  MaterialScratch& w = h.scratch[k];
  const auto a = static_cast<std::size_t>(first);
  MaterialSpan b;
  b.n = n;
  b.nxv = f.nxv;
  b.rho = f.rho.data() + a;
  b.e = f.e.data() + a;
  b.p = f.p.data() + a;
  b.T = f.T.data() + a;
  b.cs = f.cs.data() + a;
  b.usm = f.usm.data() + a;
  b.s = f.s.data() + 6 * a;
  b.xv = f.xv.data() + static_cast<std::size_t>(f.nxv) * a;
  b.rho_new = w.rho_new.data() + a;
  b.d = w.d.data() + 6 * a;
  b.shear = w.shear.data() + a;
  b.dpde = w.dpde.data() + a;
  b.dpdr = w.dpdr.data() + a;
  b.dpdt = w.dpdt.data() + a;
  b.dedr = w.dedr.data() + a;
  b.dedt = w.dedt.data() + a;
  b.S = w.S.data() + a;
  b.ist = w.ist.data() + a;
  b.nit = w.nit.data() + 3 * a;
  return b;
}

}  // namespace ver::hydro
