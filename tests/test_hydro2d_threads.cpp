// Threads over blocks of rows in the 2D host: a run of two gases (a mixed interface, a free and
// a transmissive side) on 1, 2 and 3 threads gives bit for bit the same state (every array
// compared with memcmp), the step included; the VTK and cells CSV files it writes (formatted in
// chunks on the threads) are the same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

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

TEST(Hydro2dThreads, ResultsAreBitForBitThoseOfOneThread) {
  auto one = run(1);
  EXPECT_GT(one.state.cycle, 30);
  for (int threads : {2, 3}) {
    const auto many = run(threads);
    const auto& a = one.state;
    const auto& b = many.state;
    EXPECT_EQ(a.cycle, b.cycle);
    EXPECT_EQ(a.dt_prev, b.dt_prev);
    EXPECT_TRUE(t2::same_bits(a.r, b.r) && t2::same_bits(a.z, b.z) && t2::same_bits(a.ur, b.ur) &&
                t2::same_bits(a.uz, b.uz) && t2::same_bits(a.q, b.q))
        << threads << " threads";
    for (std::size_t k = 0; k < a.mats.size(); ++k)
      EXPECT_TRUE(t2::same_bits(a.mats[k].vol, b.mats[k].vol) &&
                  t2::same_bits(a.mats[k].rho, b.mats[k].rho) &&
                  t2::same_bits(a.mats[k].e, b.mats[k].e) &&
                  t2::same_bits(a.mats[k].p, b.mats[k].p))
          << threads << " threads, material " << k;
    EXPECT_EQ(a.balance.boundary_work, b.balance.boundary_work);
  }
  EXPECT_THROW(ver::hydro2d::use_threads2d(one, 0), std::invalid_argument);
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
