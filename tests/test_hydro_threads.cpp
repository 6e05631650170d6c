// Threads over the blocks of the VER hook calls: a run on 2 threads is bit for bit the run on
// 1 thread (every state array, the counters, the profiles and the summary), in both modes; the
// pool runs every chunk exactly once; a failing block call reports the same first failing
// cell, status and message on 1 and 2 threads.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro/materials/ver_material.hpp"
#include "driver_stub/hydro/output/run.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

namespace fs = std::filesystem;
using ver::test::same_bits;
using ver::test::slurp;
using ver::test::without_clock;

std::string sand_deck(const std::string& mode, int threads) {
  ver::test::CopperOnSand d;
  d.mode = mode;
  d.tstop = 1.2e-6;
  d.edit = 0.4e-6;
  d.control = fmt::format("block = 7  threads = {}", threads);
  d.cells = 120;
  return ver::test::copper_on_sand_deck(d);
}

struct Finished {
  ver::hydro::Hydro h;
  fs::path dir;
};

Finished run(const std::string& mode, int threads) {
  Finished f{ver::test::make(sand_deck(mode, threads), "threads.in"), {}};
  f.dir = fs::path(testing::TempDir()) / fmt::format("hydro_threads_{}_{}", mode, threads);
  fs::remove_all(f.dir);
  ver::hydro::RunOptions o;
  o.out_dir = f.dir;
  o.log = nullptr;
  const auto outcome = ver::hydro::run_deck(f.h, o);
  EXPECT_TRUE(outcome.completed) << outcome.message;
  return f;
}

class Threads : public ::testing::TestWithParam<const char*> {};

TEST_P(Threads, TwoThreadsGiveTheOneThreadRunBitForBit) {
  const Finished one = run(GetParam(), 1);
  const Finished two = run(GetParam(), 2);
  EXPECT_EQ(two.h.materials[1].model->threads(), 2);
  const auto& a = one.h.state;
  const auto& b = two.h.state;
  ASSERT_EQ(a.cycle, b.cycle);
  EXPECT_GT(a.cycle, 20);
  EXPECT_EQ(std::memcmp(&a.t, &b.t, sizeof a.t), 0);
  for (const auto v : {&ver::hydro::State::x, &ver::hydro::State::u, &ver::hydro::State::q})
    EXPECT_TRUE(same_bits(a.*v, b.*v));
  for (std::size_t k = 0; k < a.mats.size(); ++k) {
    const auto& fa = a.mats[k];
    const auto& fb = b.mats[k];
    using F = ver::hydro::MaterialField;
    for (const auto v :
         {&F::vol, &F::mass, &F::rho, &F::e, &F::p, &F::T, &F::cs, &F::usm, &F::s, &F::xv})
      EXPECT_TRUE(same_bits(fa.*v, fb.*v)) << "material " << k;
  }
  EXPECT_EQ(a.counters.hook_calls, b.counters.hook_calls);
  EXPECT_EQ(a.counters.newton_iterations, b.counters.newton_iterations);
  EXPECT_EQ(a.counters.retries, b.counters.retries);
  for (const auto& name : {"profile_0000.csv", "profile_0001.csv", "profile_0003.csv"})
    EXPECT_EQ(ver::test::data_lines(slurp(one.dir / name)),
              ver::test::data_lines(slurp(two.dir / name)))
        << name;
  EXPECT_EQ(without_clock(slurp(one.dir / "summary.json")),
            without_clock(slurp(two.dir / "summary.json")));
  // timing.json names the threads and counts the VERDRV cells of every cycle
  const std::string timing = slurp(two.dir / "timing.json");
  EXPECT_NE(timing.find("\"threads\": 2"), std::string::npos) << timing;
  EXPECT_NE(timing.find("\"VERDRV\""), std::string::npos);
  EXPECT_EQ(one.h.materials[1].model->hook_clocks()->verdrv.cells,
            two.h.materials[1].model->hook_clocks()->verdrv.cells);
  EXPECT_GT(two.h.clocks.strength[0].cells, 0);  // copper's Steinberg-Guinan calls are timed
}

INSTANTIATE_TEST_SUITE_P(BothModes, Threads, ::testing::Values("lagrangian", "eulerian"));

TEST(ThreadsPool, RunsEveryChunkOnce) {
  ver::hydro::BlockPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  for (const int n : {0, 1, 2, 5, 97}) {
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
    for (int round = 0; round < 20; ++round) pool.run(n, [&](int i) { hits[i].fetch_add(1); });
    for (int i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 20) << "n " << n << " chunk " << i;
  }
}

TEST(ThreadsPool, FirstFailingBlockReportsTheSameOnOneAndTwoThreads) {
  ver::hydro::Hydro h = ver::test::make(sand_deck("lagrangian", 1), "threads.in");
  const int k = 1;
  const int n = 100, nblk = 7;
  const auto& f = h.state.mats[k];
  int first = 0;
  while (!f.present(first)) ++first;
  // n cells of the sand's state, two of them (in chunks 5 and 11) at a negative energy far out
  // of range
  std::vector<double> xv, rho, e;
  for (int i = 0; i < n; ++i) {
    const auto col = f.xv.begin() + static_cast<long>(ver::hydro::VerModel::kNx) * first;
    xv.insert(xv.end(), col, col + ver::hydro::VerModel::kNx);
    rho.push_back(f.rho[first]);
    e.push_back(f.e[first]);
  }
  e[38] = -1e30;
  e[80] = -1e30;
  const auto call = [&](int threads) {
    ver::hydro::use_threads(h, threads);
    std::vector<double> p(n), T(n), cs(n), dpdr(n), dpdt(n), dedr(n), dedt(n), S(n);
    std::vector<int> ist(n), nit(n);
    const ver::hydro::EosArrays o{p.data(),    T.data(),    cs.data(), dpdr.data(), dpdt.data(),
                                  dedr.data(), dedt.data(), S.data(),  ist.data(),  nit.data()};
    return ver::hydro::ver_model_of(*h.materials[k].model)
        ->eos_energy(n, nblk, xv.data(), rho.data(), e.data(), o);
  };
  const ver::hydro::HookResult one = call(1);
  const ver::hydro::HookResult two = call(2);
  ASSERT_FALSE(one.ok());
  EXPECT_EQ(one.cell, 38);
  EXPECT_EQ(two.ierr, one.ierr);
  EXPECT_EQ(two.cell, one.cell);
  EXPECT_EQ(two.status, one.status);
  EXPECT_EQ(two.message, one.message);
  EXPECT_FALSE(one.message.empty());
}

}  // namespace
