// Cost per cell of the P-alpha comparator (driver_stub/hydro/materials/p_alpha*.cpp,
// docs/palpha.md), on blocks of N = 1e5 cells as the host calls it in one cycle, to set next to the
// two-phase model's bench_update (VERDRV's update_cell) and bench_eos (EOSVEV's energy form)
// figures.
//
// Cells: "regime" 0 = the sand bed ahead of the shock (rho within 1e-5 of 0.4 g/cm3, e = 0,
// alpha = alpha0: elastic, below Pe); 1 = shocked cells: states of the direct Hugoniot at
// pressures log-uniform in [0.02, 40] GPa (1000 distinct states, repeated), each given a further
// compression of 0 .. 0.5 % at its energy (the crush solve or, above Ps, alpha = 1).
// Benchmarks:
//   BM_PAlphaEos/regime:R     eos_block with the elastic path (the energy predictor, the commit)
//   BM_PAlphaFrozen/regime:R  eos_block with alpha frozen (the end-of-cycle EOS)
//   BM_PAlphaStrength         the von Mises update (G, Y scaled by 1/alpha)
//   BM_PAlphaCycle/regime:R   what one host cycle costs per cell: predictor + commit + frozen
//                             EOS + strength (compare: VERDRV + two EOSVEV calls)
// Counters: ns_per_cell (the console appends "s" to inverted rates: "ns_per_cell=812s" reads
// 812 ns), mean_its / max_its of the alpha-p solve, failures (cells with a status; must be 0).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "driver_stub/hydro/materials/p_alpha_hugoniot.hpp"
#include "driver_stub/hydro/materials/p_alpha_input.hpp"

namespace {

using namespace ver::hydro;

constexpr int kCells = 100000;

const PAlphaMaterial& sand() {
  static const PAlphaMaterial m = [] {
    PAlphaParams k;
    k.pe = 1e7;
    k.ps = 1.25e10;
    k.n = 2.0;
    k.ce = 2e5;
    const VonMisesParams vm;
    return make_p_alpha("bench", 0, "sand", k, &vm, VER_DATA_DIR "/VP_data");
  }();
  return m;
}

struct Block {
  std::vector<double> rho, e, p_old, phi;
  std::vector<double> p, T, cs, dpde, d, s, shear;
};

Block make_block(int regime) {
  const PAlpha& pa = sand().model;
  Block b;
  std::mt19937_64 gen(20261213);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<PAlphaHugoniotPoint> hug;
  if (regime == 1)
    for (int i = 0; i < 1000; ++i)
      hug.push_back(p_alpha_hugoniot_at_pressure(
          pa, 0.0, 2e8 * std::pow(2000.0, u01(gen))));  // 0.02 .. 40 GPa
  for (int i = 0; i < kCells; ++i) {
    if (regime == 0) {
      b.rho.push_back(0.4 * (1.0 + 1e-5 * u01(gen)));
      b.e.push_back(0.0);
      b.p_old.push_back(pa.initial_pressure());
      b.phi.push_back(1.0 / pa.alpha0());
    } else {
      const PAlphaHugoniotPoint& h = hug[static_cast<std::size_t>(i) % hug.size()];
      b.rho.push_back(h.rho * (1.0 + 5e-3 * u01(gen)));
      b.e.push_back(h.e);
      b.p_old.push_back(h.p);
      b.phi.push_back(1.0 / h.alpha);
    }
  }
  for (auto* v : {&b.p, &b.T, &b.cs, &b.dpde, &b.shear}) v->assign(kCells, 0.0);
  b.s.assign(6 * static_cast<std::size_t>(kCells), 0.0);
  b.d.assign(6 * static_cast<std::size_t>(kCells), 0.0);
  for (int i = 0; i < kCells; ++i) {  // uniaxial compression at 1e5 1/s
    b.d[6 * static_cast<std::size_t>(i)] = -1e5;
  }
  return b;
}

void per_cell(benchmark::State& state) {
  state.counters["ns_per_cell"] = benchmark::Counter(
      static_cast<double>(kCells) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Iterations and failures over the block (after the timed loop).
void solve_counters(benchmark::State& state, const Block& b, ElasticRule rule) {
  const PAlpha& pa = sand().model;
  double its = 0.0, max_its = 0.0, failures = 0.0;
  for (int i = 0; i < kCells; ++i) {
    const PAlphaCell c = pa.cell(b.rho[i], b.e[i], 1.0 / b.phi[i], b.p_old[i], rule);
    its += c.iterations;
    max_its = std::max(max_its, static_cast<double>(c.iterations));
    failures += c.status == PAlphaStatus::kOk ? 0.0 : 1.0;
  }
  state.counters["mean_its"] = its / kCells;
  state.counters["max_its"] = max_its;
  state.counters["failures"] = failures;
}

void run_eos(benchmark::State& state, ElasticRule rule) {
  Block b = make_block(static_cast<int>(state.range(0)));
  const PAlpha& pa = sand().model;
  for (auto _ : state) {
    const int bad =
        pa.eos_block(kCells, b.rho.data(), b.e.data(), b.p_old.data(), b.phi.data(), 1, rule, false,
                     b.p.data(), b.T.data(), b.cs.data(), b.dpde.data(), nullptr);
    benchmark::DoNotOptimize(bad);
    benchmark::DoNotOptimize(b.p.data());
    benchmark::ClobberMemory();
  }
  solve_counters(state, b, rule);
  per_cell(state);
}

void BM_PAlphaEos(benchmark::State& state) {
  run_eos(state, ElasticRule::kPath);
}
void BM_PAlphaFrozen(benchmark::State& state) {
  run_eos(state, ElasticRule::kFrozen);
}
BENCHMARK(BM_PAlphaEos)->ArgName("regime")->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PAlphaFrozen)->ArgName("regime")->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_PAlphaStrength(benchmark::State& state) {
  Block b = make_block(1);
  const PAlphaStrength& s = sand().strength;
  for (auto _ : state) {
    s.update_block(kCells, 1e-9, b.phi.data(), 1, b.d.data(), b.s.data(), b.shear.data());
    benchmark::DoNotOptimize(b.s.data());
    benchmark::ClobberMemory();
  }
  per_cell(state);
}
BENCHMARK(BM_PAlphaStrength)->Unit(benchmark::kMillisecond);

void BM_PAlphaCycle(benchmark::State& state) {
  Block b = make_block(static_cast<int>(state.range(0)));
  const PAlpha& pa = sand().model;
  const PAlphaStrength& s = sand().strength;
  std::vector<double> phi = b.phi;
  for (auto _ : state) {
    s.update_block(kCells, 1e-9, phi.data(), 1, b.d.data(), b.s.data(), b.shear.data());
    // the energy predictor, the commit (stores alpha), the end-of-cycle EOS
    pa.eos_block(kCells, b.rho.data(), b.e.data(), b.p_old.data(), phi.data(), 1,
                 ElasticRule::kPath, false, b.p.data(), b.T.data(), b.cs.data(), b.dpde.data(),
                 nullptr);
    pa.eos_block(kCells, b.rho.data(), b.e.data(), b.p_old.data(), phi.data(), 1,
                 ElasticRule::kPath, true, b.p.data(), b.T.data(), b.cs.data(), b.dpde.data(),
                 nullptr);
    pa.eos_block(kCells, b.rho.data(), b.e.data(), nullptr, phi.data(), 1, ElasticRule::kFrozen,
                 true, b.p.data(), b.T.data(), b.cs.data(), b.dpde.data(), nullptr);
    benchmark::DoNotOptimize(b.p.data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    phi = b.phi;  // the same start state every iteration
    state.ResumeTiming();
  }
  solve_counters(state, b, ElasticRule::kPath);
  per_cell(state);
}
BENCHMARK(BM_PAlphaCycle)->ArgName("regime")->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
