// Cost of the Fortran-ABI layer (abi/ver_abi.h): the hook-level cost per cell of EOSVEV
// (energy form on a block, host units, column-major extra variables) and VERDRV (Lagrangian
// update) against the direct C++ calls (eos::energy_form, ver::update_cell in model units) on
// the same 1e5 cells. The ABI must cost under 5 % more.
//
// Benchmarks (counter ns_per_cell; the console appends an "s" to inverted rates):
//   BM_DirectEnergyForm        energy_form over arrays of model-unit states, 8 outputs per cell
//   BM_AbiEosvev/nblk:N        EOSVEV over the same states in host units, in blocks of N cells
//   BM_DirectUpdateCell        update_cell over the same compression states
//   BM_AbiVerdrv/nblk:N        VERDRV over them
// After the Google Benchmark run, main() times the direct and the ABI loops in 31 adjacent
// pairs (thread CPU time, alternating which goes first) and prints the median ratio
// ABI / direct for each pair. Run --benchmark_filter=NONE for the ratios alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "abi/ver_abi.h"
#include "eos_module/mixture.hpp"
#include "ep_module/material.hpp"
#include "ep_module/update.hpp"
#include "isv/views.hpp"
#include "isv/host_units.hpp"

namespace {

namespace host = ver::isv::host;
constexpr int kCells = 100000;

/// The report's deck through the ABI, and the same material through the core.
struct Setup {
  std::vector<double> ui = std::vector<double>(VER_NUI), gc = std::vector<double>(VER_NGC),
                      dc = std::vector<double>(VER_NDC), ec = std::vector<double>(VER_NEC);
  ver::Material core;
  Setup() {
    const double r0 = 0.4, t0 = 0.00121107266, cv = 2.65;
    const std::string file = VER_DATA_DIR "/VP_data", name = "SAND";
    int ierr = -1;
    eosvei_(&r0, &t0, &cv, ec.data(), &ierr);
    uinep_(file.data(), name.data(), ui.data(), &ierr, file.size(), name.size());
    uinchk_(ui.data(), gc.data(), dc.data(), ec.data(), &ierr);
    if (ierr != VER_OK) std::fprintf(stderr, "bench_abi: the deck failed (%d)\n", ierr);
    core = *ver::load_material(file, name).material;
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

/// EOS states: 1e5 cells, density 0.4 .. 1.2 g/cm3 with the solid 0 .. 2 % compressed, energy
/// up to 0.5 (km/s)^2 (gas temperatures to about 1e5 K), strains to 1e-3.
struct EosStates {
  std::vector<double> rho, e_model, e_host, sve;
  std::vector<ver::eos::MixtureIsv> isv;
  EosStates() : rho(kCells), e_model(kCells), e_host(kCells), sve(13 * kCells), isv(kCells) {
    const double c = setup().core.dc.c_init;
    for (int i = 0; i < kCells; ++i) {
      const double f = std::fmod(0.618033988749895 * i, 1.0), g = std::fmod(0.41421356 * i, 1.0);
      rho[i] = 0.4 * (1.0 + 2.0 * f);
      const double rho2 = 2.65 * (1.0 + 0.02 * g);
      double* col = sve.data() + 13 * static_cast<std::size_t>(i);
      for (int j = 0; j < 13; ++j) col[j] = 0.0;
      col[VER_EOS_CRMS - 1] = c;
      col[VER_EOS_RTET - 1] = 1.0 - rho[i] * (1.0 - c) / rho2;
      col[VER_EOS_XIR - 1] = 1e-6 * g * host::kSpecificEntropy.to_host;
      col[VER_EOS_ER11 - 1] = 1e-3 * g;
      col[VER_EOS_LMR11 - 1] = -1e-3 * g;
      col[VER_EOS_ER12 - 1] = 5e-4 * f;
      col[VER_EOS_LMR12 - 1] = -5e-4 * f;
      e_model[i] = 0.5 * f * g;
      e_host[i] = e_model[i] * host::kSpecificEnergy.to_host;
      isv[i] = ver::isv::load_thermo(col);  // the same states in model units
    }
  }
};

const EosStates& eos_states() {
  static const EosStates s;
  return s;
}

struct EosOutputs {
  std::vector<double> p, t, cs, dpdr, dpdt, dedr, dedt, s;
  std::vector<int> ist, nit;
  EosOutputs()
      : p(kCells),
        t(kCells),
        cs(kCells),
        dpdr(kCells),
        dpdt(kCells),
        dedr(kCells),
        dedt(kCells),
        s(kCells),
        ist(kCells),
        nit(kCells) {}
};

void direct_eos(EosOutputs& o) {
  const EosStates& st = eos_states();
  const ver::eos::MixtureConstants& k = setup().core.eos;
  for (int i = 0; i < kCells; ++i) {
    const ver::eos::MixturePoint pt = ver::eos::energy_form(k, st.rho[i], st.e_model[i], st.isv[i]);
    o.p[i] = pt.mix.p;
    o.t[i] = pt.mix.T;
    o.cs[i] = pt.cs;
    o.dpdr[i] = pt.mix.dp_drho_T;
    o.dpdt[i] = pt.mix.dp_dT_rho;
    o.dedr[i] = pt.mix.de_drho_T;
    o.dedt[i] = pt.mix.de_dT_rho;
    o.s[i] = pt.S;
    o.ist[i] = static_cast<int>(pt.status);
    o.nit[i] = pt.iterations;
  }
}

int abi_eos(EosOutputs& o, int nblk) {
  const EosStates& st = eos_states();
  const Setup& su = setup();
  const int nxe = 13;
  int worst = VER_OK;
  for (int first = 0; first < kCells; first += nblk) {
    int n = std::min(nblk, kCells - first), ierr = -1;
    const auto f = static_cast<std::size_t>(first);
    eosvev_(&n, su.ui.data(), su.gc.data(), su.dc.data(), &nxe, st.sve.data() + 13 * f,
            st.rho.data() + f, st.e_host.data() + f, o.p.data() + f, o.t.data() + f,
            o.cs.data() + f, o.dpdr.data() + f, o.dpdt.data() + f, o.dedr.data() + f,
            o.dedt.data() + f, o.s.data() + f, o.ist.data() + f, o.nit.data() + f, &ierr);
    worst = std::max(worst, ierr);
  }
  return worst;
}

/// Lagrangian states: uniaxial compression of the initial sand by 0 .. 30 % in 0.1 us.
struct DrvStates {
  double dt_host = 1e-7;
  std::vector<double> rho, p, d, sv;
  std::vector<ver::CellInput> in;
  std::vector<ver::CeIsv> isv;
  DrvStates() : rho(kCells), p(kCells), d(6 * kCells), sv(15 * kCells), in(kCells), isv(kCells) {
    const ver::Material& m = setup().core;
    for (int i = 0; i < kCells; ++i) {
      const double f = std::fmod(0.618033988749895 * i, 1.0);
      double* col = sv.data() + 15 * static_cast<std::size_t>(i);
      for (int j = 0; j < 15; ++j) col[j] = 0.0;
      col[VER_CE_CMS - 1] = m.dc.c_init;
      col[VER_CE_TET - 1] = m.dc.theta_init;
      col[VER_CE_RHOO - 1] = 0.4;
      rho[i] = 0.4 * (1.0 + 0.3 * f);
      p[i] = 1e6 + 1e9 * f;
      for (int j = 0; j < 6; ++j) d[6 * i + j] = 0.0;
      d[6 * i] = -std::log(rho[i] / 0.4) / dt_host;
      d[6 * i + 3] = 1e3 * f;
      for (int j = 0; j < 6; ++j) in[i].D[j] = d[6 * i + j] * host::kStrainRate.to_model;
      in[i].dt = dt_host * host::kTime.to_model;
      in[i].rho_new = rho[i];
      in[i].p_old = p[i] * host::kPressure.to_model;
      isv[i] = ver::isv::load_ce(col);
    }
  }
};

const DrvStates& drv_states() {
  static const DrvStates s;
  return s;
}

struct DrvOutputs {
  std::vector<double> sig, sv, usm;
  std::vector<ver::CeIsv> isv;
  std::vector<int> ist, nit;
  DrvOutputs()
      : sig(6 * kCells),
        sv(drv_states().sv),
        usm(kCells),
        isv(drv_states().isv),
        ist(kCells),
        nit(3 * kCells) {}
};

void direct_drv(DrvOutputs& o) {
  const DrvStates& st = drv_states();
  const ver::UpdateConstants k = ver::update_constants(setup().core);
  const ver::ModelLevels levels;
  for (int i = 0; i < kCells; ++i) {
    ver::CeIsv isv = st.isv[i];  // the same state at n every repetition
    const ver::CellResult r = ver::update_cell(k, levels, st.in[i], isv);
    for (int j = 0; j < 6; ++j) o.sig[6 * i + j] = r.s[j];
    o.usm[i] = r.usm;
    o.isv[i] = isv;
    o.ist[i] = static_cast<int>(r.status);
    o.nit[3 * i] = r.compaction_iterations;
    o.nit[3 * i + 1] = r.heat_iterations;
    o.nit[3 * i + 2] = r.strength_iterations;
  }
}

int abi_drv(DrvOutputs& o, int nblk) {
  const DrvStates& st = drv_states();
  const Setup& su = setup();
  std::memcpy(o.sv.data(), st.sv.data(), st.sv.size() * sizeof(double));  // the state at n
  const int nx = 15;
  int worst = VER_OK;
  for (int first = 0; first < kCells; first += nblk) {
    int n = std::min(nblk, kCells - first), ierr = -1;
    const auto f = static_cast<std::size_t>(first);
    verdrv_(&n, &nx, &st.dt_host, su.ui.data(), su.gc.data(), su.dc.data(), st.rho.data() + f,
            st.p.data() + f, st.d.data() + 6 * f, o.sig.data() + 6 * f, o.sv.data() + 15 * f,
            o.usm.data() + f, o.ist.data() + f, o.nit.data() + 3 * f, &ierr);
    worst = std::max(worst, ierr);
  }
  return worst;
}

void per_cell(benchmark::State& state) {
  state.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCells,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DirectEnergyForm(benchmark::State& state) {
  EosOutputs o;
  for (auto _ : state) {
    direct_eos(o);
    benchmark::DoNotOptimize(o.p.data());
  }
  per_cell(state);
}

void BM_AbiEosvev(benchmark::State& state) {
  EosOutputs o;
  int ierr = 0;
  for (auto _ : state) {
    ierr = abi_eos(o, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(o.p.data());
  }
  per_cell(state);
  state.counters["ierr"] = ierr;
}

void BM_DirectUpdateCell(benchmark::State& state) {
  DrvOutputs o;
  for (auto _ : state) {
    direct_drv(o);
    benchmark::DoNotOptimize(o.sig.data());
  }
  per_cell(state);
}

void BM_AbiVerdrv(benchmark::State& state) {
  DrvOutputs o;
  int ierr = 0;
  for (auto _ : state) {
    ierr = abi_drv(o, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(o.sig.data());
  }
  per_cell(state);
  state.counters["ierr"] = ierr;
}

BENCHMARK(BM_DirectEnergyForm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AbiEosvev)
    ->ArgName("nblk")
    ->Arg(kCells)
    ->Arg(128)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DirectUpdateCell)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AbiVerdrv)
    ->ArgName("nblk")
    ->Arg(kCells)
    ->Arg(128)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond);

/// CPU time of this thread (less sensitive than wall time to other processes on the machine).
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class F>
double seconds(F&& f) {
  const double t0 = thread_seconds();
  f();
  return thread_seconds() - t0;
}

constexpr int kPairs = 31;

/// Paired timing of a direct loop and its ABI counterpart: kPairs adjacent pairs (alternating
/// which goes first); the figure is the median of the per-pair ratios, which cancels the slow
/// drifts of a shared machine far better than a ratio of two minima.
void ratio(const char* what, int nblk, auto&& direct, auto&& abi) {
  std::vector<double> ratios, t_direct, t_abi;
  for (int r = 0; r < kPairs; ++r) {
    double td = 0.0, ta = 0.0;
    if (r % 2 == 0) td = seconds(direct);
    ta = seconds([&] { abi(nblk); });
    if (r % 2 == 1) td = seconds(direct);
    ratios.push_back(ta / td);
    t_direct.push_back(td);
    t_abi.push_back(ta);
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double q = median(ratios);
  std::printf(
      "%-8s NBLK = %6d: direct %7.1f ns/cell, ABI %7.1f ns/cell (medians), ratio %.4f "
      "(%+.2f %%) %s\n",
      what, nblk, 1e9 * median(t_direct) / kCells, 1e9 * median(t_abi) / kCells, q,
      100.0 * (q - 1.0), q < 1.05 ? "[< 5 %: ok]" : "[>= 5 %: OVER BUDGET]");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  EosOutputs eo;
  DrvOutputs dro;
  std::printf(
      "\nABI cost per cell against the direct C++ call (thread CPU time, median of %d "
      "paired runs):\n",
      kPairs);
  for (int nblk : {kCells, 128})
    ratio(
        "EOSVEV", nblk, [&] { direct_eos(eo); }, [&](int n) { abi_eos(eo, n); });
  for (int nblk : {kCells, 128})
    ratio(
        "VERDRV", nblk, [&] { direct_drv(dro); }, [&](int n) { abi_drv(dro, n); });
  return 0;
}
