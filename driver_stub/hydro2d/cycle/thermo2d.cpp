#include "driver_stub/hydro2d/cycle/thermo2d.hpp"

#include <fmt/format.h>

#include "driver_stub/hydro/materials/ideal_gas.hpp"
#include "driver_stub/hydro2d/cycle/runs2d.hpp"

namespace ver::hydro2d {

namespace {

hydro::IdealGas ideal_gas(const Gas2d& gas) {
  hydro::IdealGasParams params;
  params.gamma = gas.gamma;
  params.cv = gas.cv;
  return hydro::IdealGas(params);
}

}  // namespace

Failure2d eos_runs(const Host2d& h, int k, const std::vector<hydro::Run>& runs, const double* rho,
                   const double* e, const Eos2dOut& out) {
  const hydro::IdealGas gas = ideal_gas(h.setup.materials[k]);
  for (const hydro::Run& run : runs) {
    const int a = run.first;
    const int bad =
        gas.energy_block(run.count, rho + a, e + a, out.p + a, out.T + a, out.cs + a, out.dpde + a);
    if (bad >= 0) {
      Failure2d f;
      f.failed = true;
      f.cell = a + bad;
      f.material = k;
      f.reason = fmt::format("EOS out of range: rho = {:.6g} g/cm3, e = {:.6g} erg/g", rho[a + bad],
                             e[a + bad]);
      return f;
    }
  }
  return {};
}

double energy_at_pressure(const Gas2d& gas, double rho, double p) {
  return ideal_gas(gas).energy_at_pressure(rho, p);
}

Failure2d finish_thermo2d(Host2d& h) {
  for (int k = 0; k < h.nmat(); ++k) {
    hydro::MaterialField& f = h.state.mats[k];
    MaterialWork2d& w = h.work.mats[k];
    find_row_runs(f.vol, h.state.mesh.nr, w.runs);
    const Eos2dOut out{f.p.data(), f.T.data(), f.cs.data(), w.dpde.data()};
    if (Failure2d fail = eos_runs(h, k, w.runs, f.rho.data(), f.e.data(), out); fail.failed)
      return fail;
    for (const hydro::Run& run : w.runs)
      for (int c = run.first; c < run.first + run.count; ++c)
        f.usm[c] = f.rho[c] * f.cs[c] * f.cs[c];
  }
  return {};
}

}  // namespace ver::hydro2d
