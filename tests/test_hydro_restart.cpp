// Restart dumps: a run stopped at a cycle and resumed from its dump ends bit for bit like the
// uninterrupted run (profiles, tracer histories, summary, every state array); corrupted,
// truncated and foreign dumps are rejected.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "driver_stub/hydro/output/restart.hpp"
#include "driver_stub/hydro/output/run.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

namespace fs = std::filesystem;
using ver::test::same_bits;
using ver::test::slurp;
using ver::test::without_clock;

std::string sand_deck(const std::string& mode, int cells = 80) {
  ver::test::CopperOnSand d;
  d.mode = mode;
  d.tstop = 2e-6;
  d.edit = 0.5e-6;
  d.cells = cells;
  d.tail = "tracer\n  add 0.7  add 0.9\n  interval 1e-7\nendtracer\n";
  return ver::test::copper_on_sand_deck(d);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("hydro_restart_" + name);
  fs::remove_all(d);
  return d;
}

/// Runs `h` with its outputs in `dir`: from its start, or from the dump `resume`; stopped after
/// cycle `stop` (0: to tstop). True when it completed.
bool run_leg(ver::hydro::Hydro& h, const fs::path& dir, long stop = 0,
             const fs::path& resume = {}) {
  ver::hydro::RunOptions o;
  o.log = nullptr;
  o.out_dir = dir;
  o.stop_cycle = stop;
  o.resume = resume;
  return ver::hydro::run_deck(h, o).completed;
}

/// The resumed run `h3` (outputs in `b`) equals the uninterrupted `h1` (outputs in `a`): every
/// state array bit for bit, every profile and tracer file byte for byte, the summary but its
/// wall-clock lines.
void expect_same_run(const ver::hydro::Hydro& h1, const fs::path& a, const ver::hydro::Hydro& h3,
                     const fs::path& b) {
  EXPECT_EQ(h3.state.cycle, h1.state.cycle);
  EXPECT_EQ(h3.state.t, h1.state.t);
  EXPECT_TRUE(same_bits(h3.state.x, h1.state.x));
  EXPECT_TRUE(same_bits(h3.state.u, h1.state.u));
  EXPECT_TRUE(same_bits(h3.state.q, h1.state.q));
  for (std::size_t k = 0; k < h1.state.mats.size(); ++k) {
    const auto &f1 = h1.state.mats[k], &f3 = h3.state.mats[k];
    for (const auto& [x1, x3] : {std::pair{&f1.vol, &f3.vol},
                                 {&f1.mass, &f3.mass},
                                 {&f1.e, &f3.e},
                                 {&f1.p, &f3.p},
                                 {&f1.s, &f3.s},
                                 {&f1.xv, &f3.xv}})
      EXPECT_TRUE(same_bits(*x1, *x3)) << k;
  }
  int profiles = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("profile_", 0) == 0 || name.rfind("tracer_", 0) == 0) {
      EXPECT_EQ(ver::test::first_line(slurp(entry.path())), ver::test::first_line(slurp(b / name)))
          << name;
      EXPECT_EQ(ver::test::data_lines(slurp(entry.path())), ver::test::data_lines(slurp(b / name)))
          << name;
      ++profiles;
    }
  }
  EXPECT_EQ(profiles, 5 + 2);  // t = 0, 0.5, 1, 1.5, 2 us and two tracers
  EXPECT_EQ(without_clock(slurp(a / "summary.json")), without_clock(slurp(b / "summary.json")));
}

class Restart : public ::testing::TestWithParam<const char*> {};

TEST_P(Restart, ResumedRunIsBitForBitTheUninterruptedOne) {
  const std::string deck = sand_deck(GetParam());
  const fs::path a = fresh_dir(std::string(GetParam()) + "_a");
  const fs::path b = fresh_dir(std::string(GetParam()) + "_b");
  ver::hydro::Hydro h1 = ver::test::make(deck);
  ASSERT_TRUE(run_leg(h1, a));
  const long total = h1.state.cycle;
  ASSERT_GT(total, 20);

  ver::hydro::Hydro h2 = ver::test::make(deck);
  const long stop = total / 2 + 3;  // between two edits, tracer records in flight
  EXPECT_FALSE(run_leg(h2, b, stop));
  const fs::path dump = b / fmt::format("restart_{:08d}.dump", stop);
  ASSERT_TRUE(fs::exists(dump));

  ver::hydro::Hydro h3 = ver::test::make(deck);
  ASSERT_TRUE(run_leg(h3, b, 0, dump));
  EXPECT_EQ(h3.state.cycle, total);
  expect_same_run(h1, a, h3, b);
}

TEST_P(Restart, StoppedAndResumedAtSeveralPointsInAChain) {
  // Stops after the first cycle, at an edit cycle, between edits and before the last cycle,
  // each leg resumed from the previous leg's dump: the end is the uninterrupted run's.
  const std::string deck = sand_deck(GetParam());
  const fs::path a = fresh_dir(std::string(GetParam()) + "_chain_a");
  const fs::path b = fresh_dir(std::string(GetParam()) + "_chain_b");
  ver::hydro::Hydro h1 = ver::test::make(deck);
  ASSERT_TRUE(run_leg(h1, a));
  const long total = h1.state.cycle;
  ASSERT_GT(total, 20);
  long edit_cycle = 0;  // the cycle of the second profile (t = 0.5 us), from its header line
  {
    std::istringstream head(slurp(a / "profile_0001.csv"));
    std::string word;
    while (head >> word)
      if (word == "cycle") break;
    head >> edit_cycle;
  }
  ASSERT_GT(edit_cycle, 1);
  ASSERT_LT(edit_cycle, total / 2);
  fs::path dump;
  for (const long stop : {1L, edit_cycle, total / 2 + 3, total - 1}) {
    SCOPED_TRACE(fmt::format("stop after cycle {} of {}", stop, total));
    ver::hydro::Hydro h = ver::test::make(deck);
    EXPECT_FALSE(run_leg(h, b, stop, dump));
    EXPECT_EQ(h.state.cycle, stop);
    dump = b / fmt::format("restart_{:08d}.dump", stop);
    ASSERT_TRUE(fs::exists(dump));
  }
  ver::hydro::Hydro h3 = ver::test::make(deck);
  ASSERT_TRUE(run_leg(h3, b, 0, dump));
  expect_same_run(h1, a, h3, b);
}

INSTANTIATE_TEST_SUITE_P(BothModes, Restart, ::testing::Values("lagrangian", "eulerian"));

std::string read_error(const std::string& deck, const fs::path& dump) {
  ver::hydro::Hydro h = ver::test::make(deck);
  ver::hydro::RunBook book;
  try {
    ver::hydro::read_dump(h, book, dump);
  } catch (const ver::hydro::DumpError& e) {
    return e.what();
  }
  return "";
}

TEST(Restart, DamagedOrForeignDumpsAreRejected) {
  const std::string deck = sand_deck("eulerian", 40);
  const fs::path d = fresh_dir("damaged");
  ver::hydro::Hydro h = ver::test::make(deck);
  run_leg(h, d, 10);
  const fs::path dump = d / "restart_00000010.dump";
  ASSERT_TRUE(fs::exists(dump));
  EXPECT_EQ(read_error(deck, dump), "");
  const std::string good = slurp(dump);

  const auto write = [&](const std::string& bytes) {
    const fs::path p = d / "bad.dump";
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  };
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  EXPECT_NE(read_error(deck, write(flipped)).find("checksum mismatch"), std::string::npos);
  EXPECT_NE(read_error(deck, write(good.substr(0, good.size() / 3))).find("checksum"),
            std::string::npos);
  EXPECT_NE(read_error(deck, write(good.substr(0, 10))).find("not a ver hydro restart dump"),
            std::string::npos);
  EXPECT_NE(read_error(deck, write("garbage")).find("not a ver hydro restart dump"),
            std::string::npos);
  EXPECT_NE(read_error(sand_deck("eulerian", 41), dump).find("written for another deck"),
            std::string::npos);
  EXPECT_NE(read_error(deck, d / "missing.dump").find("cannot open"), std::string::npos);
}

TEST(Restart, EveryTruncationAndByteFlipIsRejected) {
  // Dumps cut at many lengths and with a byte flipped at many places, in both modes: each one
  // refused with a message, none accepted, nothing crashes (ASan in CI).
  for (const char* mode : {"lagrangian", "eulerian"}) {
    const std::string deck = sand_deck(mode, 24);
    const fs::path d = fresh_dir(std::string("sweep_") + mode);
    ver::hydro::Hydro h = ver::test::make(deck);
    run_leg(h, d, 7);
    const fs::path dump = d / "restart_00000007.dump";
    ASSERT_TRUE(fs::exists(dump));
    const std::string good = slurp(dump);
    ASSERT_GT(good.size(), 1000u);
    const fs::path bad = d / "bad.dump";
    const std::size_t stride = good.size() / 97 + 1;
    int cases = 0;
    for (std::size_t n = 0; n < good.size(); n += stride) {
      std::ofstream(bad, std::ios::binary | std::ios::trunc) << good.substr(0, n);
      EXPECT_NE(read_error(deck, bad), "") << mode << ": accepted a dump cut at " << n;
      std::string flipped = good;
      flipped[n] = static_cast<char>(flipped[n] ^ 0x01);
      std::ofstream(bad, std::ios::binary | std::ios::trunc) << flipped;
      EXPECT_NE(read_error(deck, bad), "") << mode << ": accepted a flip at byte " << n;
      cases += 2;
    }
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << good << "extra";
    EXPECT_NE(read_error(deck, bad), "") << "trailing bytes accepted";
    EXPECT_GT(cases, 190);
  }
}

}  // namespace
