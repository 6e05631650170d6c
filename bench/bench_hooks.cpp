// Every block hook of abi/ver_abi.h as the mock host calls it (host units, one column of 28
// extra variables per cell: the 15 CE values then the 13 EOS values) on N = 1e5 cells, in
// blocks of NBLK = 256, against a streaming pass over the same arrays (the memory-bound floor
// of that hook: the same loads and stores, no physics).
//
// Benchmarks (counter ns_per_cell; the console appends an "s" to inverted rates):
//   BM_Verdrv/level:L        VERDRV, L = 0 full, 1 no heat exchange (adiabatic phases),
//                            2 instantaneous temperature equilibrium, 3 instantaneous pressure
//                            equilibrium, 4 no strength (VP_data STRENGTH / HEATX / COMPACT)
//   BM_Verswp, BM_Eosvev, BM_Eosves, BM_Versto   the other per-cycle hooks (full model)
//   BM_Stream<Hook>          the streaming floor of each hook
//   BM_VerdrvThreads/threads:T, BM_EosvevThreads/threads:T   the blocks on T threads of the
//                            host's BlockPool (wall time; T = 1, 2: the speed-up)
// States: the sand compressed by 0 .. 30 % in 0.1 us from its initial state, pressures to
// 1 GPa, shear rates to 1e3 1/s (as bench_abi); the EOS states are VERDRV's results after a
// VERSWP. Every timed VERDRV starts from the same state at n (restored outside the timing).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "abi/ver_abi.h"
#include "driver_stub/hydro/cycle/block_pool.hpp"

namespace {

constexpr int kCells = 100000;
constexpr int kNblk = 256;
constexpr int kNx = VER_NX_CE + VER_NX_EOS;  // 28

/// The report's deck through the hooks, with a model level's UI overrides.
struct Deck {
  std::vector<double> ui = std::vector<double>(VER_NUI), gc = std::vector<double>(VER_NGC),
                      dc = std::vector<double>(VER_NDC), ec = std::vector<double>(VER_NEC);
  std::vector<double> rinit = std::vector<double>(VER_NX_CE);
  explicit Deck(int level) {
    const double r0 = 0.4, t0 = 0.00121107266, cv = 2.65;
    const std::string file = VER_DATA_DIR "/VP_data", name = "SAND";
    int ierr = -1;
    eosvei_(&r0, &t0, &cv, ec.data(), &ierr);
    uinep_(file.data(), name.data(), ui.data(), &ierr, file.size(), name.size());
    if (level == 1) ui[VER_UI_HEATX - 1] = 1;
    if (level == 2) ui[VER_UI_HEATX - 1] = 2;
    if (level == 3) ui[VER_UI_COMPACT - 1] = 1;
    if (level == 4) ui[VER_UI_STRENGTH - 1] = 0;
    uinchk_(ui.data(), gc.data(), dc.data(), ec.data(), &ierr);
    if (ierr != VER_OK) std::fprintf(stderr, "bench_hooks: the deck failed (%d)\n", ierr);
    int nx = 0;
    std::string names(500, ' '), keys(100, ' ');
    std::vector<double> rdim(VER_NRDIM * VER_NX_CE);
    std::vector<int> adv(VER_NX_CE), type(VER_NX_CE);
    uinisv_(ui.data(), gc.data(), dc.data(), &nx, names.data(), keys.data(), rinit.data(),
            rdim.data(), adv.data(), type.data(), &ierr, names.size(), keys.size());
  }
};

const Deck& deck(int level) {
  static const std::vector<Deck> decks{Deck(0), Deck(1), Deck(2), Deck(3), Deck(4)};
  return decks[static_cast<std::size_t>(level)];
}

/// The arrays of one material on kCells cells, as the host keeps them.
struct Arrays {
  double dt = 1e-7;  // s
  std::vector<double> rho, p, d, sig, xv, usm, e, T, cs, dpdr, dpdt, dedr, dedt, S;
  std::vector<int> ist, nit;
  Arrays()
      : rho(kCells),
        p(kCells),
        d(6 * kCells),
        sig(6 * kCells),
        xv(kNx * kCells),
        usm(kCells),
        e(kCells),
        T(kCells),
        cs(kCells),
        dpdr(kCells),
        dpdt(kCells),
        dedr(kCells),
        dedt(kCells),
        S(kCells),
        ist(kCells),
        nit(3 * kCells) {}
};

int verdrv(const Deck& k, Arrays& a, int first, int n) {
  int ierr = 0;
  const int nx = kNx;
  const auto f = static_cast<std::size_t>(first);
  verdrv_(&n, &nx, &a.dt, k.ui.data(), k.gc.data(), k.dc.data(), a.rho.data() + f, a.p.data() + f,
          a.d.data() + 6 * f, a.sig.data() + 6 * f, a.xv.data() + kNx * f, a.usm.data() + f,
          a.ist.data() + f, a.nit.data() + 3 * f, &ierr);
  return ierr;
}

int verswp(Arrays& a, int first, int n) {
  int ierr = 0;
  const int nx = kNx;
  double* col = a.xv.data() + kNx * static_cast<std::size_t>(first);
  verswp_(&n, &nx, col, &nx, col + VER_NX_CE, &ierr);
  return ierr;
}

int eosvev(const Deck& k, Arrays& a, int first, int n) {
  int ierr = 0;
  const int nx = kNx;
  const auto f = static_cast<std::size_t>(first);
  eosvev_(&n, k.ui.data(), k.gc.data(), k.dc.data(), &nx, a.xv.data() + kNx * f + VER_NX_CE,
          a.rho.data() + f, a.e.data() + f, a.p.data() + f, a.T.data() + f, a.cs.data() + f,
          a.dpdr.data() + f, a.dpdt.data() + f, a.dedr.data() + f, a.dedt.data() + f,
          a.S.data() + f, a.ist.data() + f, a.nit.data() + f, &ierr);
  return ierr;
}

int eosves(const Deck& k, Arrays& a, int first, int n) {
  int ierr = 0;
  const int nx = kNx;
  const auto f = static_cast<std::size_t>(first);
  eosves_(&n, k.ui.data(), k.gc.data(), k.dc.data(), &nx, a.xv.data() + kNx * f + VER_NX_CE,
          a.rho.data() + f, a.T.data() + f, a.p.data() + f, a.e.data() + f, a.cs.data() + f,
          a.dpdr.data() + f, a.dpdt.data() + f, a.dedr.data() + f, a.dedt.data() + f,
          a.S.data() + f, a.ist.data() + f, a.nit.data() + f, &ierr);
  return ierr;
}

int versto(Arrays& a, int first, int n) {
  int ierr = 0;
  const int nx = kNx;
  const auto f = static_cast<std::size_t>(first);
  versto_(&n, &nx, a.rho.data() + f, a.S.data() + f, a.xv.data() + kNx * f, &ierr);
  return ierr;
}

/// hook(first, n) on blocks of kNblk cells; the worst IERR.
template <class Hook>
int blocks(Hook&& hook) {
  int worst = VER_OK;
  for (int first = 0; first < kCells; first += kNblk)
    worst = std::max<int>(worst, hook(first, std::min(kNblk, kCells - first)));
  return worst;
}

/// The states at n (VERDRV's input) and the EOS states after one VERDRV + VERSWP + EOSVEV.
struct States {
  Arrays at_n, after;
  States() {
    const Deck& k = deck(0);
    Arrays& a = at_n;
    for (int i = 0; i < kCells; ++i) {
      const double f = std::fmod(0.618033988749895 * i, 1.0);
      double* col = a.xv.data() + kNx * static_cast<std::size_t>(i);
      std::copy(k.rinit.begin(), k.rinit.end(), col);
      a.rho[i] = 0.4 * (1.0 + 0.3 * f);
      a.p[i] = 1e6 + 1e9 * f;
      a.d[6 * i] = -std::log(a.rho[i] / 0.4) / a.dt;
      a.d[6 * i + 3] = 1e3 * f;
    }
    blocks([&](int f, int n) { return verswp(a, f, n); });
    after = a;
    int ierr = blocks([&](int f, int n) { return verdrv(k, after, f, n); });
    ierr = std::max(ierr, blocks([&](int f, int n) { return verswp(after, f, n); }));
    // the energy of each cell at its new state: from the temperature form at T = T0 .. 3 T0
    for (int i = 0; i < kCells; ++i)
      after.T[i] = 0.0252 * (1.0 + 2.0 * std::fmod(0.41421356 * i, 1.0));
    ierr = std::max(ierr, blocks([&](int f, int n) { return eosves(k, after, f, n); }));
    ierr = std::max(ierr, blocks([&](int f, int n) { return eosvev(k, after, f, n); }));
    if (ierr != VER_OK) std::fprintf(stderr, "bench_hooks: preparing the states: IERR %d\n", ierr);
  }
};

const States& states() {
  static const States s;
  return s;
}

/// ns per cell; the worst IERR; the mean iterations per cell when nit is given (its first
/// `per` x kCells entries: 3 solves per cell for VERDRV, 1 for the EOS hooks).
void per_cell(benchmark::State& state, int ierr, const std::vector<int>* nit = nullptr,
              int per = 1) {
  state.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCells,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ierr"] = ierr;
  if (nit != nullptr) {
    double sum = 0.0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(per) * kCells; ++i) sum += (*nit)[i];
    state.counters["newton_per_cell"] = sum / kCells;
  }
}

void BM_Verdrv(benchmark::State& state) {
  const Deck& k = deck(static_cast<int>(state.range(0)));
  Arrays a = states().at_n;
  int ierr = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(a.xv.data(), states().at_n.xv.data(), a.xv.size() * sizeof(double));
    state.ResumeTiming();
    ierr = blocks([&](int f, int n) { return verdrv(k, a, f, n); });
    benchmark::DoNotOptimize(a.sig.data());
  }
  per_cell(state, ierr, &a.nit, 3);
}

void BM_Verswp(benchmark::State& state) {
  Arrays a = states().after;
  int ierr = 0;
  for (auto _ : state) {
    ierr = blocks([&](int f, int n) { return verswp(a, f, n); });
    benchmark::DoNotOptimize(a.xv.data());
  }
  per_cell(state, ierr);
}

void BM_Eosvev(benchmark::State& state) {
  Arrays a = states().after;
  int ierr = 0;
  for (auto _ : state) {
    ierr = blocks([&](int f, int n) { return eosvev(deck(0), a, f, n); });
    benchmark::DoNotOptimize(a.p.data());
  }
  per_cell(state, ierr, &a.nit);
}

void BM_Eosves(benchmark::State& state) {
  Arrays a = states().after;
  int ierr = 0;
  for (auto _ : state) {
    ierr = blocks([&](int f, int n) { return eosves(deck(0), a, f, n); });
    benchmark::DoNotOptimize(a.e.data());
  }
  per_cell(state, ierr, &a.nit);
}

void BM_Versto(benchmark::State& state) {
  Arrays a = states().after;
  int ierr = 0;
  for (auto _ : state) {
    ierr = blocks([&](int f, int n) { return versto(a, f, n); });
    benchmark::DoNotOptimize(a.xv.data());
  }
  per_cell(state, ierr);
}

// The streaming floors: each reads what its hook reads and writes what it writes, with one
// multiply-add per value, in the same blocks.

void BM_StreamVerdrv(benchmark::State& state) {
  Arrays a = states().at_n;
  for (auto _ : state) {
    blocks([&](int first, int n) {
      for (int i = first; i < first + n; ++i) {
        double* col = a.xv.data() + kNx * static_cast<std::size_t>(i);
        double acc = a.rho[i] + a.p[i];
        for (int r = 0; r < 6; ++r) acc += a.d[6 * i + r];
        for (int r = 0; r < VER_NX_CE; ++r) {
          acc += col[r];
          col[r] = 0.5 * col[r] + 1e-30 * acc;
        }
        for (int r = 0; r < 6; ++r) a.sig[6 * i + r] = 1e-30 * acc;
        a.usm[i] = acc;
        a.ist[i] = 0;
        for (int r = 0; r < 3; ++r) a.nit[3 * i + r] = r;
      }
      return VER_OK;
    });
    benchmark::ClobberMemory();
  }
  per_cell(state, 0);
}

void BM_StreamVerswp(benchmark::State& state) {
  Arrays a = states().after;
  for (auto _ : state) {
    blocks([&](int first, int n) {
      for (int i = first; i < first + n; ++i) {
        double* col = a.xv.data() + kNx * static_cast<std::size_t>(i);
        for (int r = 0; r < VER_NX_EOS; ++r) col[VER_NX_CE + r] = 1.0000001 * col[r];
      }
      return VER_OK;
    });
    benchmark::ClobberMemory();
  }
  per_cell(state, 0);
}

void BM_StreamEos(benchmark::State& state) {
  Arrays a = states().after;
  for (auto _ : state) {
    blocks([&](int first, int n) {
      for (int i = first; i < first + n; ++i) {
        const double* col = a.xv.data() + kNx * static_cast<std::size_t>(i) + VER_NX_CE;
        double acc = a.rho[i] + a.e[i];
        for (int r = 0; r < VER_NX_EOS; ++r) acc += col[r];
        a.p[i] = acc;
        a.T[i] = 2.0 * acc;
        a.cs[i] = 3.0 * acc;
        a.dpdr[i] = 4.0 * acc;
        a.dpdt[i] = 5.0 * acc;
        a.dedr[i] = 6.0 * acc;
        a.dedt[i] = 7.0 * acc;
        a.S[i] = 8.0 * acc;
        a.ist[i] = 0;
        a.nit[i] = 1;
      }
      return VER_OK;
    });
    benchmark::ClobberMemory();
  }
  per_cell(state, 0);
}

void BM_StreamVersto(benchmark::State& state) {
  Arrays a = states().after;
  for (auto _ : state) {
    blocks([&](int first, int n) {
      for (int i = first; i < first + n; ++i) {
        double* col = a.xv.data() + kNx * static_cast<std::size_t>(i);
        col[VER_CE_RHOO - 1] = a.rho[i];
        col[VER_CE_ENT - 1] = a.S[i];
      }
      return VER_OK;
    });
    benchmark::ClobberMemory();
  }
  per_cell(state, 0);
}

// The blocks on T threads of the host's pool (wall time).

void BM_VerdrvThreads(benchmark::State& state) {
  ver::hydro::BlockPool pool(static_cast<int>(state.range(0)));
  Arrays a = states().at_n;
  const int chunks = (kCells + kNblk - 1) / kNblk;
  std::vector<int> ierr(static_cast<std::size_t>(chunks));
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(a.xv.data(), states().at_n.xv.data(), a.xv.size() * sizeof(double));
    state.ResumeTiming();
    pool.run(chunks, [&](int c) {
      ierr[c] = verdrv(deck(0), a, c * kNblk, std::min(kNblk, kCells - c * kNblk));
    });
    benchmark::DoNotOptimize(a.sig.data());
  }
  per_cell(state, *std::max_element(ierr.begin(), ierr.end()));
}

void BM_EosvevThreads(benchmark::State& state) {
  ver::hydro::BlockPool pool(static_cast<int>(state.range(0)));
  Arrays a = states().after;
  const int chunks = (kCells + kNblk - 1) / kNblk;
  std::vector<int> ierr(static_cast<std::size_t>(chunks));
  for (auto _ : state) {
    pool.run(chunks, [&](int c) {
      ierr[c] = eosvev(deck(0), a, c * kNblk, std::min(kNblk, kCells - c * kNblk));
    });
    benchmark::DoNotOptimize(a.p.data());
  }
  per_cell(state, *std::max_element(ierr.begin(), ierr.end()));
}

BENCHMARK(BM_Verdrv)->ArgName("level")->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamVerdrv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Verswp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamVerswp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eosvev)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eosves)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamEos)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Versto)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamVersto)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerdrvThreads)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EosvevThreads)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
