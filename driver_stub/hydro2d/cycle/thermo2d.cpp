#include "driver_stub/hydro2d/cycle/thermo2d.hpp"

#include <fmt/format.h>

#include "driver_stub/hydro/materials/ideal_gas.hpp"
#include "driver_stub/hydro2d/cycle/rows2d.hpp"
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

Failure2d eos_runs(const Host2d& h, int k, const std::vector<hydro::Run>& runs, int first, int end,
                   const double* rho, const double* e, const Eos2dOut& out) {
  const hydro::IdealGas gas = ideal_gas(h.setup.materials[k]);
  for (const hydro::Run& run : runs) {
    const int a = run.first;
    if (a < first || a >= end) continue;
    const int bad =
        gas.energy_block(run.count, rho + a, e + a, out.p + a, out.T + a, out.cs + a, out.dpde + a);
    if (bad >= 0) {
      return hydro::failure_at(k, a + bad,
                               fmt::format("EOS out of range: rho = {:.6g} g/cm3, e = {:.6g} erg/g",
                                           rho[a + bad], e[a + bad]));
    }
  }
  return {};
}

double energy_at_pressure(const Gas2d& gas, double rho, double p) {
  return ideal_gas(gas).energy_at_pressure(rho, p);
}

Failure2d finish_thermo2d(Host2d& h) {
  const int nr = h.state.mesh.nr;
  for (int k = 0; k < h.nmat(); ++k) {
    hydro::MaterialField& f = h.state.mats[k];
    MaterialWork2d& w = h.work.mats[k];
    find_row_runs(f.vol, nr, w.runs);
    const Eos2dOut out{f.p.data(), f.T.data(), f.cs.data(), w.dpde.data()};
    for_row_chunks(h, h.state.mesh.nz, [&](int chunk, int j0, int j1) {
      Failure2d& fail = h.work.chunk_failures[chunk];
      fail = eos_runs(h, k, w.runs, j0 * nr, j1 * nr, f.rho.data(), f.e.data(), out);
      if (fail.failed) return;
      for (const hydro::Run& run : w.runs)
        if (run.first >= j0 * nr && run.first < j1 * nr)
          for (int c = run.first; c < run.first + run.count; ++c)
            f.usm[c] = f.rho[c] * f.cs[c] * f.cs[c];
    });
    if (Failure2d fail = first_failure(h.work.chunk_failures); fail.failed) return fail;
  }
  return {};
}

}  // namespace ver::hydro2d
