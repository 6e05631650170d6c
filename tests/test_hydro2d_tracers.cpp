// Tracers of the 2D host (driver_stub/hydro2d/output/tracers2d.hpp, locate2d.hpp): points are
// found in a distorted quadrilateral mesh with their logical coordinates; a tracer in a
// uniformly translating gas moves exactly with it; a tracer on the axis stays on it; in a
// Lagrangian run every tracer keeps its logical place in its cell; the CSV has the 1D host's
// header and reads back to the recorded values.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"
#include "driver_stub/hydro2d/output/cell_values2d.hpp"
#include "driver_stub/hydro2d/output/series2d.hpp"
#include "tests/test_hydro2d_support.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

namespace h2 = ver::hydro2d;
using h2::Boundary2d;
using h2::Geometry;

/// The point of cell c at logical coordinates (xi, eta) of the state's nodes.
std::array<double, 2> image(const h2::State2d& s, const h2::CellPoint& p) {
  const auto nodes = h2::quad_nodes(s.mesh.nr, p.cell % s.mesh.nr, p.cell / s.mesh.nr);
  const auto w = h2::bilinear_weights(p.xi, p.eta);
  std::array<double, 2> x{0.0, 0.0};
  for (int k = 0; k < 4; ++k) {
    x[0] += w[k] * s.r[nodes[k]];
    x[1] += w[k] * s.z[nodes[k]];
  }
  return x;
}

TEST(Hydro2dTracers, PointsAreFoundInADistortedMeshWithTheirLogicalCoordinates) {
  auto h = h2::make_host2d(
      ver::test2d::gas_setup(Geometry::kAxisymmetric, 7, 9, 1.0, 1.2, 1.4, 1.0, 0.5, -0.3));
  auto& s = h.state;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> shift(-0.3, 0.3), unit(0.0, 1.0);
  const double dr = 0.5 / 7, dz = 1.5 / 9;
  for (int j = 1; j < s.mesh.nz; ++j)  // interior nodes moved by up to 30 % of a cell
    for (int i = 1; i < s.mesh.nr; ++i) {
      const int n = s.mesh.node(i, j);
      s.r[n] += dr * shift(rng);
      s.z[n] += dz * shift(rng);
    }
  int found = 0;
  for (int trial = 0; trial < 400; ++trial) {
    h2::CellPoint p;
    p.cell = static_cast<int>(unit(rng) * s.mesh.cells()) % s.mesh.cells();
    p.xi = 0.01 + 0.98 * unit(rng);
    p.eta = 0.01 + 0.98 * unit(rng);
    const auto x = image(s, p);
    const int hint = trial % 3 == 0 ? -1 : (trial % 3 == 1 ? p.cell : (p.cell + 31) % 63);
    const auto q = h2::locate2d(s, x[0], x[1], hint);
    ASSERT_EQ(q.cell, p.cell) << trial;
    EXPECT_NEAR(q.xi, p.xi, 1e-12);
    EXPECT_NEAR(q.eta, p.eta, 1e-12);
    ++found;
  }
  EXPECT_EQ(found, 400);
  EXPECT_EQ(h2::locate2d(s, 0.49, 0.0).cell, -1);  // outside the mesh
  EXPECT_EQ(h2::locate2d(s, 0.7, 1.21).cell, -1);
  const auto corner = h2::locate2d(s, 1.0, 1.2);  // the mesh's last node
  EXPECT_EQ(corner.cell, s.mesh.cells() - 1);
  EXPECT_DOUBLE_EQ(corner.xi, 1.0);
  EXPECT_DOUBLE_EQ(corner.eta, 1.0);
  h2::Tracers2d tr;
  try {
    h2::add_tracer2d(h, tr, 2.0, 0.5);
    ADD_FAILURE() << "a tracer outside the mesh was added";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "tracer at r = 2 cm, z = 0.5 cm: no cell of the mesh holds it");
  }
}

/// A cold gas (p = 0: no force) moving uniformly at u, every side free.
h2::Host2d translating(Geometry g, double ur, double uz) {
  auto s = ver::test2d::gas_setup(g, 6, 8, 1.0, 1.0, 1.4, 0.0);
  s.sides = {g == Geometry::kAxisymmetric ? Boundary2d::kAxis : Boundary2d::kFree,
             Boundary2d::kFree, Boundary2d::kFree, Boundary2d::kFree};
  s.regions[0].ur = ur;
  s.regions[0].uz = uz;
  s.control.dt_initial = 0.01;
  s.control.dt_max = 0.01;
  return h2::make_host2d(s);
}

TEST(Hydro2dTracers, ATracerInAUniformlyTranslatingGasMovesExactlyWithIt) {
  struct Case {
    Geometry g;
    double ur, uz;
  };
  for (const Case& c :
       {Case{Geometry::kPlanar, 0.7, -0.4}, Case{Geometry::kAxisymmetric, 0.0, 0.9}}) {
    auto h = translating(c.g, c.ur, c.uz);
    h2::Series2d series;
    const std::vector<std::array<double, 2>> starts{{0.31, 0.47}, {0.5, 0.5}, {0.05, 0.93}};
    for (const auto& x : starts) h2::add_tracer2d(h, series.tracers, x[0], x[1]);
    EXPECT_THROW(h2::move_tracers2d(h, series.tracers), std::logic_error);  // no cycle run
    for (int cycle = 0; cycle < 30; ++cycle) {
      h2::run_cycle2d(h, 1.0);
      h2::after_cycle2d(h, series);
    }
    const double t = h.state.t;
    ASSERT_NEAR(t, 0.3, 1e-12);
    for (std::size_t k = 0; k < starts.size(); ++k) {
      EXPECT_NEAR(series.tracers.r[k], starts[k][0] + c.ur * t, 1e-14) << k;
      EXPECT_NEAR(series.tracers.z[k], starts[k][1] + c.uz * t, 1e-14) << k;
      // its cell's values: the gas's own, its velocity the gas's
      const auto& hist = series.tracers.history[k];
      const auto cols = h2::tracer_columns2d(h);
      ASSERT_EQ(hist.size(), 30 * cols.size());
      const double* last = hist.data() + hist.size() - cols.size();
      EXPECT_EQ(last[0], t);
      EXPECT_NEAR(last[3], c.ur, 1e-15);
      EXPECT_NEAR(last[4], c.uz, 1e-15);
      EXPECT_NEAR(last[7], 1.0, 1e-13);    // vf_gas
      EXPECT_NEAR(last[8], 1.0, 1e-13);    // rho
      EXPECT_NEAR(last[12], c.ur, 1e-15);  // u_r of the cell
      EXPECT_NEAR(last[13], c.uz, 1e-15);
    }
  }
}

/// The two gases of the threads and restart tests: a hot helium cylinder on the axis in air.
h2::Host2d two_gases() {
  return h2::make_host2d(ver::test2d::two_gases(9, 12));
}

TEST(Hydro2dTracers, OnTheAxisATracerStaysOnItAndEveryTracerKeepsItsPlaceInItsCell) {
  auto h = two_gases();
  h2::Series2d series;
  series.tracers.interval = 0.02;
  std::vector<h2::CellPoint> places;
  const std::vector<std::array<double, 2>> starts{{0.0, 0.2},  {0.0, 0.55}, {0.0, 0.8},
                                                  {0.3, 0.31}, {0.44, 0.7}, {0.9, 1.3}};
  for (const auto& x : starts) {
    h2::add_tracer2d(h, series.tracers, x[0], x[1]);
    places.push_back(h2::locate2d(h.state, x[0], x[1]));
  }
  const int node = h.state.mesh.node(4, 6);  // a tracer on an interior node follows it
  const double r_node = h.state.r[node], z_node = h.state.z[node];
  h2::add_tracer2d(h, series.tracers, r_node, z_node);
  while (h.state.t < 0.15) {
    h2::run_cycle2d(h, 0.15);
    h2::after_cycle2d(h, series);
  }
  const auto& tr = series.tracers;
  const auto& s = h.state;
  double moved = 0.0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const auto x = image(s, places[k]);  // the same logical place in the moved cell
    EXPECT_NEAR(tr.r[k], x[0], 1e-12) << k;
    EXPECT_NEAR(tr.z[k], x[1], 1e-12) << k;
    moved = std::max(moved, std::hypot(tr.r[k] - starts[k][0], tr.z[k] - starts[k][1]));
    if (starts[k][0] == 0.0) {
      EXPECT_EQ(tr.r[k], 0.0) << k;  // on the axis, exactly
    }
  }
  EXPECT_GT(moved, 0.02);                     // the flow moved them by more than a tenth of a cell
  EXPECT_GT(std::abs(tr.z[1] - 0.55), 1e-3);  // the axis tracer in the hot gas moved along it
  EXPECT_NEAR(tr.r.back(), s.r[node], 1e-12);
  EXPECT_NEAR(tr.z.back(), s.z[node], 1e-12);
  EXPECT_GT(std::hypot(s.r[node] - r_node, s.z[node] - z_node), 1e-3);
  for (std::size_t k = 0; k < tr.r.size(); ++k) EXPECT_GE(tr.cell[k], 0);
  // the records: at t = 0 .. 0.14 by 0.02, plus the first cycle's (t >= next_record = 0)
  EXPECT_EQ(tr.history[0].size(), 8 * h2::tracer_columns2d(h).size());
}

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Hydro2dTracers, TheCsvHasTheHostsHeaderAndReadsBackToTheRecords) {
  auto h = two_gases();
  h2::Series2d series;
  series.comment = "# run_id 00000000deadbeef; ver test\n# deck| title tracers\n";
  h2::add_tracer2d(h, series.tracers, 0.3, 0.31);
  h2::add_tracer2d(h, series.tracers, 0.0, 1.0);
  const auto dir = ver::test::fresh_dir("hydro2d_tracers_", "csv");
  std::filesystem::create_directories(dir);
  h2::write_edit2d(h, series, dir);
  for (int c = 0; c < 12; ++c) {
    h2::run_cycle2d(h, 1.0);
    h2::after_cycle2d(h, series);
  }
  const auto files = h2::write_edit2d(h, series, dir);
  ASSERT_EQ(files.tracers.size(), 2u);
  const auto cols = h2::tracer_columns2d(h);
  const auto lines = lines_of(files.tracers[0]);
  ASSERT_EQ(lines.size(), 4u + 13u);  // 3 comment lines, the header, t = 0 and 12 cycles (the
  // edit after the last cycle does not record its time again)
  EXPECT_EQ(lines[0],
            "# tracer 1 starting at r = 0.3 cm, z = 0.31 cm; host units as in the cells CSV");
  EXPECT_EQ(lines[1], "# run_id 00000000deadbeef; ver test");
  EXPECT_EQ(lines[2], "# deck| title tracers");
  std::string header;
  for (const auto& c : cols) header += (header.empty() ? "" : ",") + c;
  EXPECT_EQ(lines[3], header);
  EXPECT_EQ(lines[3],
            "t,r_tracer,z_tracer,ur_tracer,uz_tracer,i,j,vf_gas,vf_helium,rho,p,T,e,u_r,u_z,q,"
            "rho_gas,p_gas,T_gas,e_gas,rho_helium,p_helium,T_helium,e_helium,void_fraction");
  const auto& hist = series.tracers.history[0];
  for (std::size_t row = 0; row < 13; ++row) {
    std::stringstream ss(lines[4 + row]);
    std::string cell;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      ASSERT_TRUE(std::getline(ss, cell, ','));
      EXPECT_EQ(std::stod(cell), hist[row * cols.size() + c]) << "row " << row << " " << cols[c];
    }
  }
  // the tracer's cell values are the cells CSV's values of that cell
  std::vector<double> values;
  const int c = series.tracers.cell[0];
  h2::cell_values2d(h, c, {}, values);
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(hist[hist.size() - values.size() + k], values[k]) << cols[7 + k];
  EXPECT_THROW(h2::write_tracers2d(h, series.tracers, "/nonexistent/dir"), std::runtime_error);
}

}  // namespace
