// Throughput of the Lagrangian constitutive update (ep_module/update.hpp) on blocks of cells,
// for each model level, against a streaming pass over the same arrays (memory floor).
//
// N = 1e5 cells of the report's sand in a shocked bed: gas volume fractions from the initial
// 0.85 down to 0.01, solid strains, gas up to 1e6 K, a compressive step of up to 5 % over dt = 10
// ns. Argument "level": 0 full model, 1 adiabatic phases (no heat exchange), 2 instantaneous
// temperature equilibrium, 3 instantaneous pressure equilibrium, 4 no strength.
// Counters: ns_per_cell (the console appends "s" to inverted rates: "ns_per_cell=812s" reads
// 812 ns), mean and max iterations of the compaction, heat and strength solves (level 0: the
// compaction count is the coupled Newton's steps in (theta, r), the heat count its scalar r
// solves), fallbacks of the coupled Newton to the nested solve per 1e5 cells, failures (status
// other than kOk; must be 0). Argument "level" 5: the full model by the nested solve alone
// (ModelLevels::coupled = false), the previous solver, for comparison. Level 6: the full model
// with the kinetics at the frame's entropy (VP_data FRAME = 1, ModelLevels::frame_entropy), with
// its counters: solves per cell (entropy_iterations) and frame fallbacks to S_n per 1e5 cells.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ep_module/update.hpp"

namespace {

using namespace ver;

constexpr std::size_t kCells = 100000;

struct Block {
  UpdateConstants k;
  std::vector<CellInput> in;
  std::vector<CeIsv> isv;
};

const Block& block() {
  static const Block b = [] {
    Block out;
    const MaterialResult r = load_material(VER_DATA_DIR "/VP_data", "SAND");
    out.k = update_constants(*r.material);
    const Material& m = *r.material;
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < kCells; ++i) {
      CeIsv isv;
      isv.c = m.dc.c_init;
      isv.theta = std::exp(std::log(0.01) + u(gen) * std::log(m.dc.theta_init / 0.01));
      isv.rho_old = m.input[Key::RHO] * (1.0 - m.dc.theta_init) / (1.0 - isv.theta);
      // Solid up to about 2 T0, gas up to about e^8 T0 = 9e5 K: S + chi = 2 c S1, S - chi = 2 (1-c)
      // S2.
      const double S1 = 8.0 * m.dc.cvg * u(gen), S2 = m.input[Key::CVS] * u(gen);
      isv.S_old = isv.c * S1 + (1.0 - isv.c) * S2;
      isv.chi = isv.c * S1 - (1.0 - isv.c) * S2;
      const double lambda = 2e-3 * (u(gen) - 0.5);
      isv.lambda = {lambda, -0.5 * lambda, 0.0, 0.0, 0.0};
      for (int j = 0; j < 5; ++j) isv.e[j] = -(1.0 - isv.theta) * isv.lambda[j];
      CellInput in;
      in.dt = 1e-3;
      in.rho_new = isv.rho_old * (1.0 + 0.05 * u(gen));
      in.D = {-std::log(in.rho_new / isv.rho_old) / in.dt, 0, 0, 0, 0, 0};
      in.p_old = 3.0 * u(gen);
      out.in.push_back(in);
      out.isv.push_back(isv);
    }
    return out;
  }();
  return b;
}

ModelLevels level(int index) {
  ModelLevels l;
  if (index == 1) l.heat = HeatExchange::kAdiabatic;
  if (index == 2) l.heat = HeatExchange::kEquilibrium;
  if (index == 3) l.compaction = Compaction::kEquilibrium;
  if (index == 4) l.strength = false;
  if (index == 5) l.coupled = false;
  if (index == 6) l.frame_entropy = true;
  return l;
}

void BM_UpdateBlock(benchmark::State& state) {
  const Block& b = block();
  const ModelLevels levels = level(static_cast<int>(state.range(0)));
  std::vector<CeIsv> isv(b.isv.size());
  std::vector<CellResult> out(b.isv.size());
  for (auto _ : state) {
    std::copy(b.isv.begin(), b.isv.end(), isv.begin());
    for (std::size_t i = 0; i < kCells; ++i) out[i] = update_cell(b.k, levels, b.in[i], isv[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  double its[3] = {0, 0, 0}, max_its[3] = {0, 0, 0};
  int failures = 0, fallbacks = 0, frame_fallbacks = 0;
  double solves = 0.0;
  for (const CellResult& r : out) {
    fallbacks += r.fallbacks;
    frame_fallbacks += r.frame_fallbacks;
    solves += r.entropy_iterations;
    const int n[3] = {r.compaction_iterations, r.heat_iterations, r.strength_iterations};
    for (int j = 0; j < 3; ++j) {
      its[j] += n[j];
      max_its[j] = std::max(max_its[j], static_cast<double>(n[j]));
    }
    failures += r.status != UpdateStatus::kOk;
  }
  const char* names[3] = {"compaction", "heat", "strength"};
  for (int j = 0; j < 3; ++j) {
    state.counters[std::string("mean_its_") + names[j]] = its[j] / kCells;
    state.counters[std::string("max_its_") + names[j]] = max_its[j];
  }
  state.counters["failures"] = failures;
  state.counters["fallbacks_per_1e5"] = 1e5 * fallbacks / static_cast<double>(kCells);
  state.counters["frame_fallbacks_per_1e5"] = 1e5 * frame_fallbacks / static_cast<double>(kCells);
  state.counters["mean_solves"] = solves / kCells;
  state.counters["ns_per_cell"] = benchmark::Counter(
      static_cast<double>(kCells) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_UpdateBlock)->ArgName("level")->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

/// The memory floor: read the inputs and state of every cell, write the state and the outputs.
void BM_StreamUpdateArrays(benchmark::State& state) {
  const Block& b = block();
  std::vector<CeIsv> isv(b.isv.size());
  std::vector<CellResult> out(b.isv.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < kCells; ++i) {
      isv[i] = b.isv[i];
      isv[i].theta += b.in[i].dt * b.in[i].D[0];
      out[i].s[0] = b.in[i].rho_new;
    }
    benchmark::DoNotOptimize(isv.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_cell"] = benchmark::Counter(
      static_cast<double>(kCells) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StreamUpdateArrays)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
