// Throughput of the mixture EOS (docs/model.md section 3) on batches of cells, as a host code calls
// it: the energy form (after every remap), the temperature form, and the direct evaluation at a
// given entropy (no Newton solve), against a streaming copy of the same arrays (memory floor);
// and the energy form started from a previous entropy (BM_EnergyFormStarted, EOSVEW).
//
// Every benchmark works on N = 1e5 cells held in contiguous arrays (rho, e or T or S, and the
// 13 thermodynamic ISVs), prepared once outside the timed loop, and writes the 7 quantities of
// a host EOS call per cell (p, T or e, cs and the four derivatives) to output arrays.
//
// Argument "regime": 0 = reference-like states (near ambient, most cells of a sand bed),
//                    1 = the full spread (compressed solid, hot compressed gas, strains).
// Counters: ns_per_cell (CPU time per cell, in ns; the console appends an "s" to every inverted
// rate, so "ns_per_cell=3.04s" reads 3.04 ns), mean/max_newton_iterations over the batch,
// max_newton_iterations_ok (over the cells that converged), failures (status other than kOk /
// kImaginarySoundSpeed; must be 0), imaginary_cs (cells with cs2 <= 0, legitimate in tension),
// max_rel_err (round-trip error against the prepared state, checked after the timed loop).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "eos_module/mixture.hpp"
#include "eos_module/phases.hpp"
#include "eos_module/status.hpp"
#include "tests/sand_constants.hpp"

namespace {

using ver::eos::EosStatus;
using ver::eos::MixtureConstants;
using ver::eos::MixtureIsv;
using ver::eos::MixturePoint;

constexpr std::size_t kCells = 100000;

/// Inputs of one batch: every form's input variable, all consistent with one (rho, S, ISV).
struct Batch {
  std::vector<double> rho, S, e, T;
  // S_prev[j]: the entropy of the same cell at a thermal energy 10^-(3j+3) smaller (e - f (e -
  // e_cold), f = 1e-3, 1e-6), the starts of BM_EnergyFormStarted: a cell whose energy moved by
  // that much since its last EOS call (ENT).
  std::vector<double> S_prev[2];
  std::vector<MixtureIsv> isv;
  int imaginary_cs = 0;  // cells of the prepared batch with cs2 <= 0
};

/// The 7 outputs of a host EOS call.
struct Outputs {
  std::vector<double> p, x, cs, dp_drho_T, dp_dT_rho, de_drho_T, de_dT_rho;  // x = T or e
  explicit Outputs(std::size_t n)
      : p(n), x(n), cs(n), dp_drho_T(n), dp_dT_rho(n), de_drho_T(n), de_dT_rho(n) {}
};

/// A cell from phase compressions, phase temperatures and a strain amplitude, built exactly as
/// tests/test_eos_mixture.cpp's build() does.
struct Cell {
  double rho, S;
  MixtureIsv isv;
};

Cell build(const MixtureConstants& k, double delta1, double delta2, double T1, double T2,
           double strain) {
  const double c = ver::test::kC0;
  const double rho1 = delta1 * k.gas.rho0, rho2 = delta2 * k.solid.rho0;
  const double v = c / rho1 + (1 - c) / rho2;  // specific volumes add
  Cell b;
  b.rho = 1.0 / v;
  b.isv.c = c;
  b.isv.theta = c * b.rho / rho1;
  const double S1 = ver::eos::gas_entropy(k.gas, rho1, T1);
  const double S2 = ver::eos::solid_entropy(k.solid, rho2, T2);
  b.S = c * S1 + (1 - c) * S2;  // S1 = (S + chi)/(2c), S2 = (S - chi)/(2(1-c))
  b.isv.chi = c * S1 - (1 - c) * S2;
  b.isv.lambda = {strain, -0.3 * strain, 0.2 * strain, -0.1 * strain, 0.05 * strain};
  for (int i = 0; i < 5; ++i) b.isv.e[i] = -(1 - b.isv.theta) * b.isv.lambda[i];
  return b;
}

Batch make_batch(int regime) {
  const MixtureConstants k = ver::test::sand();
  std::mt19937 gen(20240601u + static_cast<unsigned>(regime));
  auto uniform = [&gen](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(gen);
  };
  auto log_uniform = [&uniform](double a, double b) {
    return std::exp(uniform(std::log(a), std::log(b)));
  };
  Batch batch;
  batch.rho.reserve(kCells);
  batch.S.reserve(kCells);
  batch.e.reserve(kCells);
  batch.T.reserve(kCells);
  batch.isv.reserve(kCells);
  for (std::size_t i = 0; i < kCells; ++i) {
    double d1, d2, T1, T2, strain;
    if (regime == 0) {  // near ambient: small elastic compression, slight heating
      d1 = uniform(0.98, 1.05);
      d2 = uniform(0.999, 1.002);
      T1 = uniform(293.0, 320.0);
      T2 = uniform(293.0, 300.0);
      strain = uniform(-1e-4, 1e-4);
    } else {  // full spread
      d1 = log_uniform(1.0, 2000.0);
      d2 = uniform(0.9, 2.5);
      T1 = log_uniform(293.0, 1e7);
      T2 = log_uniform(293.0, 1e5);
      strain = uniform(-2e-3, 2e-3);
    }
    const Cell cell = build(k, d1, d2, T1, T2, strain);
    const MixturePoint m = ver::eos::evaluate(k, cell.rho, cell.S, cell.isv);
    if (m.status == EosStatus::kImaginarySoundSpeed) ++batch.imaginary_cs;
    batch.rho.push_back(cell.rho);
    batch.S.push_back(cell.S);
    batch.e.push_back(m.e);
    batch.T.push_back(m.mix.T);
    batch.isv.push_back(cell.isv);
  }
  for (std::size_t i = 0; i < kCells; ++i) {
    const ver::eos::PhaseSplit ph = ver::eos::split(batch.rho[i], 0.0, batch.isv[i]);
    const double e_cold = ver::eos::cold_energy(k, ph, batch.isv[i].c);
    for (int j = 0; j < 2; ++j) {
      const double e_prev = batch.e[i] - (j == 0 ? 1e-3 : 1e-6) * (batch.e[i] - e_cold);
      batch.S_prev[j].push_back(ver::eos::energy_form(k, batch.rho[i], e_prev, batch.isv[i]).S);
    }
  }
  return batch;
}

const Batch& batch_for(std::int64_t regime) {
  static const Batch reference = make_batch(0);
  static const Batch spread = make_batch(1);
  return regime == 0 ? reference : spread;
}

const char* regime_label(std::int64_t regime) {
  return regime == 0 ? "reference" : "spread";
}

inline void store(Outputs& out, std::size_t i, const MixturePoint& m, double x) {
  out.p[i] = m.mix.p;
  out.x[i] = x;
  out.cs[i] = m.cs;
  out.dp_drho_T[i] = m.mix.dp_drho_T;
  out.dp_dT_rho[i] = m.mix.dp_dT_rho;
  out.de_drho_T[i] = m.mix.de_drho_T;
  out.de_dT_rho[i] = m.mix.de_dT_rho;
}

void clobber(Outputs& out) {
  benchmark::DoNotOptimize(out.p.data());
  benchmark::DoNotOptimize(out.x.data());
  benchmark::DoNotOptimize(out.cs.data());
  benchmark::DoNotOptimize(out.dp_drho_T.data());
  benchmark::DoNotOptimize(out.dp_dT_rho.data());
  benchmark::DoNotOptimize(out.de_drho_T.data());
  benchmark::DoNotOptimize(out.de_dT_rho.data());
  benchmark::ClobberMemory();
}

/// ns_per_cell: the iteration-invariant rate of (N * 1e-9) per CPU second, inverted, is
/// CPU seconds / (iterations * N) * 1e9.
void set_rate_counters(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kCells));
  state.counters["ns_per_cell"] = benchmark::Counter(
      static_cast<double>(kCells) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Tallies of the statuses and Newton iterations of one pass over the batch.
struct Tally {
  std::int64_t iterations = 0;
  int max_iterations = 0;
  int max_iterations_ok = 0;  // over the cells whose solve converged
  std::int64_t failures = 0;
  std::int64_t imaginary = 0;
  void add(const MixturePoint& m) {
    iterations += m.iterations;
    max_iterations = std::max(max_iterations, m.iterations);
    if (m.status == EosStatus::kImaginarySoundSpeed) {
      ++imaginary;
    } else if (m.status != EosStatus::kOk) {
      ++failures;
      return;
    }
    max_iterations_ok = std::max(max_iterations_ok, m.iterations);
  }
};

void set_tally_counters(benchmark::State& state, const Tally& tally, double max_rel_err) {
  const double passes = static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
  const double cells = static_cast<double>(kCells);
  state.counters["mean_newton_iterations"] =
      static_cast<double>(tally.iterations) / (passes * cells);
  state.counters["max_newton_iterations"] = tally.max_iterations;
  state.counters["max_newton_iterations_ok"] = tally.max_iterations_ok;
  state.counters["failures"] = static_cast<double>(tally.failures) / passes;
  state.counters["imaginary_cs"] = static_cast<double>(tally.imaginary) / passes;
  state.counters["max_rel_err"] = max_rel_err;
}

double rel_err(double got, double want) {
  const double d = std::abs(got - want) / std::max(std::abs(want), 1e-300);
  return std::isfinite(d) ? d : 1e300;  // a NaN result must show, not vanish in std::max
}

/// Times `solve(i)` (a MixturePoint) on every cell of `b`, then checks the temperature it gives
/// against the one the batch was made from; the counters and the regime label.
template <class Solve>
void time_temperature_solve(benchmark::State& state, const Batch& b, Solve solve) {
  Outputs out(kCells);
  Tally tally;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kCells; ++i) {
      const MixturePoint m = solve(i);
      tally.add(m);
      store(out, i, m, m.mix.T);
    }
    clobber(out);
  }
  double err = 0.0;  // the solve must give back the temperature the energy was made from
  for (std::size_t i = 0; i < kCells; ++i) err = std::max(err, rel_err(out.x[i], b.T[i]));
  set_rate_counters(state);
  set_tally_counters(state, tally, err);
  state.SetLabel(regime_label(state.range(0)));
}

void BM_EnergyForm(benchmark::State& state) {
  const MixtureConstants k = ver::test::sand();
  const Batch& b = batch_for(state.range(0));
  time_temperature_solve(state, b, [&](std::size_t i) {
    return ver::eos::energy_form(k, b.rho[i], b.e[i], b.isv[i]);
  });
}

/// The energy form started from S_prev (EOSVEW from ENT): the host's call after a cycle that
/// moved the cell's thermal energy by 10^-dE (argument dE: 3 or 6).
void BM_EnergyFormStarted(benchmark::State& state) {
  const MixtureConstants k = ver::test::sand();
  const Batch& b = batch_for(state.range(0));
  const std::vector<double>& start = b.S_prev[state.range(1) == 3 ? 0 : 1];
  time_temperature_solve(state, b, [&](std::size_t i) {
    return ver::eos::energy_form_from(k, b.rho[i], b.e[i], b.isv[i], start[i]);
  });
}

void BM_TemperatureForm(benchmark::State& state) {
  const MixtureConstants k = ver::test::sand();
  const Batch& b = batch_for(state.range(0));
  Outputs out(kCells);
  Tally tally;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kCells; ++i) {
      const MixturePoint m = ver::eos::temperature_form(k, b.rho[i], b.T[i], b.isv[i]);
      tally.add(m);
      store(out, i, m, m.e);
    }
    clobber(out);
  }
  // e is compared relative to its thermal scale (e itself passes through 0 near ambient).
  double err = 0.0;
  for (std::size_t i = 0; i < kCells; ++i) {
    const double scale = std::abs(b.e[i]) + k.solid.cv * b.T[i];
    const double d = std::abs(out.x[i] - b.e[i]) / scale;
    err = std::max(err, std::isfinite(d) ? d : 1e300);
  }
  set_rate_counters(state);
  set_tally_counters(state, tally, err);
  state.SetLabel(regime_label(state.range(0)));
}

void BM_EvaluateDirect(benchmark::State& state) {
  const MixtureConstants k = ver::test::sand();
  const Batch& b = batch_for(state.range(0));
  time_temperature_solve(
      state, b, [&](std::size_t i) { return ver::eos::evaluate(k, b.rho[i], b.S[i], b.isv[i]); });
}

/// Memory-bound floor: read the same 15 input doubles per cell (rho, e, 13 ISVs) and write the
/// same 7 output doubles, with a trivial combination so that every input is used.
void BM_StreamCopy(benchmark::State& state) {
  const Batch& b = batch_for(1);
  Outputs out(kCells);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kCells; ++i) {
      const MixtureIsv& v = b.isv[i];
      out.p[i] = b.rho[i] + v.c;
      out.x[i] = b.e[i] + v.theta;
      out.cs[i] = v.chi + v.e[0];
      out.dp_drho_T[i] = v.e[1] + v.e[2];
      out.dp_dT_rho[i] = v.e[3] + v.e[4];
      out.de_drho_T[i] = v.lambda[0] + v.lambda[1] + v.lambda[2];
      out.de_dT_rho[i] = v.lambda[3] + v.lambda[4];
    }
    clobber(out);
  }
  set_rate_counters(state);
}

BENCHMARK(BM_StreamCopy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateDirect)->ArgName("regime")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EnergyForm)->ArgName("regime")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EnergyFormStarted)
    ->ArgNames({"regime", "dE"})
    ->ArgsProduct({{0, 1}, {3, 6}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TemperatureForm)->ArgName("regime")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
