// A cycle that fails at every step cut stops with a message that counts the attempts made:
// the first try and `retries` cuts of the step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "driver_stub/hydro/cycle/cycle.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using namespace ver;

TEST(HydroCycle, FailureMessageCountsTheAttemptsMade) {
  for (int retries : {0, 2}) {
    test::CopperOnSand d;
    d.tstop = 1e-6;
    d.cells = 20;
    d.control = "retries = " + std::to_string(retries);
    hydro::Hydro h = test::make(test::copper_on_sand_deck(d));
    // A NaN energy in one sand cell fails every attempt (each starts again from it).
    const int sand = 1;
    const int j = h.state.cells - 1;
    ASSERT_TRUE(h.state.mats[sand].present(j));
    h.state.mats[sand].e[j] = std::numeric_limits<double>::quiet_NaN();
    hydro::State snapshot;
    try {
      hydro::run_cycle(h, d.tstop, snapshot);
      ADD_FAILURE() << "the cycle did not fail";
    } catch (const hydro::CycleError& e) {
      const std::string expected = "failed " + std::to_string(retries + 1) + " times";
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what() << " (expected \"" << expected << "\")";
    }
  }
}

}  // namespace
