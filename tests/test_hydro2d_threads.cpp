// Threads over blocks of rows in the 2D host: a run of two gases (a mixed interface, a free and
// a transmissive side) on 1, 2 and 3 threads gives bit for bit the same state (every array
// compared with memcmp), the step included, in Lagrangian and in Eulerian mode (the balance's
// sums too); the VTK and cells CSV files it writes (formatted in chunks on the threads) are the
// same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "driver_stub/hydro2d/output/cell_fields.hpp"
#include "driver_stub/hydro2d/output/cell_values2d.hpp"
#include "driver_stub/hydro2d/output/vtk_writer.hpp"
#include "tests/test_hydro2d_support.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro2d::Boundary2d;
using ver::hydro2d::Geometry;
namespace t2 = ver::test2d;

ver::hydro2d::Host2d run(int threads) {
  auto s = t2::two_gases(13, 18);
  auto h = ver::hydro2d::make_host2d(s);
  ver::hydro2d::use_threads2d(h, threads);
  ver::hydro2d::advance2d(h, 0.12);
  return h;
}

/// The balance's sums and the remap's totals of two runs, bit for bit.
void expect_same_sums(const ver::hydro2d::Host2d& one, const ver::hydro2d::Host2d& many,
                      int threads) {
  const auto& a = one.state.balance;
  const auto& b = many.state.balance;
  using B = ver::hydro::Balance;
  const std::pair<const char*, double B::*> sums[] = {{"mass_in", &B::mass_in},
                                                      {"mass_out", &B::mass_out},
                                                      {"mass_removed", &B::mass_removed},
                                                      {"energy_in", &B::energy_in},
                                                      {"energy_out", &B::energy_out},
                                                      {"energy_removed", &B::energy_removed},
                                                      {"boundary_work", &B::boundary_work},
                                                      {"remap_ke_loss", &B::remap_ke_loss},
                                                      {"remap_ke_returned", &B::remap_ke_returned}};
  for (const auto& [name, m] : sums)
    EXPECT_TRUE(t2::same_bits(std::vector<double>{a.*m}, std::vector<double>{b.*m}))
        << threads << " threads, " << name << ": " << a.*m << " against " << b.*m;
  const auto& ra = one.remap_totals;
  const auto& rb = many.remap_totals;
  EXPECT_EQ(ra.cuts, rb.cuts) << threads << " threads";
  EXPECT_EQ(ra.first_order_faces, rb.first_order_faces) << threads << " threads";
  EXPECT_EQ(ra.discards, rb.discards) << threads << " threads";
  EXPECT_EQ(ra.discarded_mass, rb.discarded_mass) << threads << " threads";
  EXPECT_EQ(ra.discarded_energy, rb.discarded_energy) << threads << " threads";
  EXPECT_EQ(ra.most_negative_loss, rb.most_negative_loss) << threads << " threads";
  EXPECT_EQ(one.state.counters.retries, many.state.counters.retries);
}

TEST(Hydro2dThreads, ResultsAreBitForBitThoseOfOneThread) {
  auto one = run(1);
  EXPECT_GT(one.state.cycle, 30);
  for (int threads : {2, 3}) {
    const auto many = run(threads);
    const auto& a = one.state;
    const auto& b = many.state;
    EXPECT_EQ(a.cycle, b.cycle);
    EXPECT_EQ(a.dt_prev, b.dt_prev);
    EXPECT_TRUE(t2::same_state(a, b)) << threads << " threads";
    expect_same_sums(one, many, threads);
  }
  EXPECT_THROW(ver::hydro2d::use_threads2d(one, 0), std::invalid_argument);
}

// Eulerian mode: the remap's loops (swept volumes, partition, fluxes, the cells' update with
// its removals and discards, the momentum sweeps, the node masses, DeBar's return) run on the
// threads too; the state and every sum of the balance are those of one thread. 40 x 56 cells:
// 14 chunks of lines along r, 10 along z, whose partial sums are added in chunk order (summed in
// another order, e.g. rotated by the thread count, DeBar's remap_ke_loss and remap_ke_returned
// differ here in their last bits). A transmissive side lets mass and energy out, mf_min
// discards traces at the interface, vf_min = 1e-3 removes slivers.
ver::hydro2d::Host2d run_eulerian(int threads) {
  auto s = t2::two_gases(40, 56);
  s.control.eulerian = true;
  s.control.mf_min = 1e-2;
  s.control.vf_min = 1e-3;
  s.sides[1] = Boundary2d::kTransmissive;
  auto h = ver::hydro2d::make_host2d(s);
  ver::hydro2d::use_threads2d(h, threads);
  ver::hydro2d::advance2d(h, 0.04);
  return h;
}

TEST(Hydro2dThreads, EulerianResultsAreBitForBitThoseOfOneThread) {
  const auto one = run_eulerian(1);
  EXPECT_GT(one.state.cycle, 20);
  EXPECT_GT(one.remap_totals.cuts, 0);
  EXPECT_GT(one.remap_totals.discards, 0);
  EXPECT_GT(one.state.balance.mass_out, 0.0);
  EXPECT_GT(one.state.balance.mass_removed, 0.0);
  EXPECT_NE(one.state.balance.remap_ke_loss, 0.0);
  EXPECT_NE(one.state.balance.energy_removed, 0.0);
  for (int threads : {2, 3}) {
    const auto many = run_eulerian(threads);
    EXPECT_TRUE(t2::same_state(one.state, many.state)) << threads << " threads";
    EXPECT_EQ(one.state.dt_prev, many.state.dt_prev);
    expect_same_sums(one, many, threads);
  }
}

std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// 60 x 80 cells: the VTK arrays and the CSV rows are several chunks each (vtk_writer.cpp,
// cell_values2d.cpp), formatted on the pool's threads and appended in order.
TEST(Hydro2dThreads, OutputFilesAreTheBytesOfOneThread) {
  std::string vtk[2], csv[2];
  for (int threads : {1, 2}) {
    auto h = ver::hydro2d::make_host2d(t2::two_gases(60, 80));
    ver::hydro2d::use_threads2d(h, threads);
    ver::hydro2d::advance2d(h, 0.02);
    const auto dir = ver::test::fresh_dir("hydro2d_threads_output_", std::to_string(threads));
    std::filesystem::create_directories(dir);
    const auto path = ver::hydro2d::write_vtk(h, ver::hydro2d::cell_fields(h), dir / "run");
    ver::hydro2d::write_cells_csv2d(h, dir / "cells.csv");
    vtk[threads - 1] = bytes(path);
    csv[threads - 1] = bytes(dir / "cells.csv");
  }
  EXPECT_GT(vtk[0].size(), 100000u);
  EXPECT_GT(csv[0].size(), 100000u);
  EXPECT_TRUE(vtk[0] == vtk[1]);
  EXPECT_TRUE(csv[0] == csv[1]);
}

}  // namespace
