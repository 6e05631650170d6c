// The cycle's state copies and state check on the host's threads (docs/host2d.md section 6):
// the snapshot copy (fixed ranges on the pool) is the assignment, src left as it was; the check
// of the state reports the serial scan's first non-finite value on any thread count.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "driver_stub/hydro2d/cycle/state_check2d.hpp"
#include "driver_stub/hydro2d/cycle/state_copy2d.hpp"
#include "tests/test_hydro2d_support.hpp"

namespace {

namespace t2 = ver::test2d;
using ver::hydro2d::State2d;

bool same_sums(const State2d& a, const State2d& b) {
  const auto &x = a.balance, &y = b.balance;
  return a.t == b.t && a.cycle == b.cycle && a.dt_prev == b.dt_prev && x.mass_in == y.mass_in &&
         x.energy_out == y.energy_out && x.boundary_work == y.boundary_work &&
         a.initial_energy == b.initial_energy && a.counters.dt_min == b.counters.dt_min &&
         a.mesh.nr == b.mesh.nr && a.mesh.z == b.mesh.z;
}

TEST(Hydro2dThreadsState, SnapshotCopyIsTheAssignment) {
  for (int threads : {1, 2, 3}) {
    auto h = ver::hydro2d::make_host2d(t2::two_gases(40, 50));
    ver::hydro2d::use_threads2d(h, threads);
    ver::hydro2d::advance2d(h, 0.02);
    ASSERT_GT(h.state.cycle, 3);
    const State2d before = h.state;
    State2d fresh;  // no storage: every array sized by the copy
    ver::hydro2d::copy_state2d(fresh, h.state, h.pool.get());
    ver::hydro2d::copy_state2d(h.snapshot, h.state, h.pool.get());  // the storage reused
    EXPECT_TRUE(t2::same_state(fresh, before) && same_sums(fresh, before)) << threads;
    EXPECT_TRUE(t2::same_state(h.snapshot, before) && same_sums(h.snapshot, before)) << threads;
    EXPECT_TRUE(t2::same_state(h.state, before) && same_sums(h.state, before)) << threads;
    std::vector<double> r;
    ver::hydro2d::copy_array2d(r, h.state.r, h.pool.get());
    EXPECT_TRUE(t2::same_bits(r, before.r));
  }
}

// Two bad values in two materials: the first of material 0 (in a later chunk of rows) is the
// serial scan's, not the lowest chunk's (material 1); then two bad velocities: the lower node.
TEST(Hydro2dThreadsState, CheckReportsTheSerialScansFirstValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int threads : {1, 2, 3}) {
    auto h = ver::hydro2d::make_host2d(t2::two_gases(13, 18));
    ver::hydro2d::use_threads2d(h, threads);
    auto& s = h.state;
    EXPECT_FALSE(ver::hydro2d::check_state2d(h).failed);
    const int helium = s.mesh.cell(1, 6), air = s.mesh.cell(10, 15);  // rows 6 and 15
    ASSERT_TRUE(s.mats[1].present(helium) && s.mats[0].present(air));
    s.mats[1].e[helium] = nan;
    s.mats[0].p[air] = std::numeric_limits<double>::infinity();
    auto f = ver::hydro2d::check_state2d(h);
    EXPECT_TRUE(f.failed && f.material == 0 && f.cell == air) << threads << ": " << f.reason;
    s.mats[0].p[air] = 1.0;
    f = ver::hydro2d::check_state2d(h);
    EXPECT_TRUE(f.failed && f.material == 1 && f.cell == helium) << threads << ": " << f.reason;
    s.mats[1].e[helium] = 1.0;
    s.ur[s.mesh.node(7, 17)] = nan;
    s.uz[s.mesh.node(2, 3)] = nan;
    f = ver::hydro2d::check_state2d(h);
    EXPECT_TRUE(f.failed &&
                f.reason.find(fmt::format("node {}", s.mesh.node(2, 3))) != std::string::npos)
        << threads << ": " << f.reason;
  }
}

}  // namespace
