// The Eulerian cycle is not a switch on round-off (docs/host.md section 5, "Non-negative
// losses"): two runs of the copper flyer on sand whose flyer velocities differ by 1 part in 1e12
// stay within 1e-6 of every column's peak. The momentum remap's loss limiter used to switch a node
// to donor cell when its kinetic-energy loss was negative, and in the flyer's uniform flow that
// loss is round-off of either sign: the switch flipped between the two runs, the flips cascaded
// from node to node and reached the reflected shock next to the copper/sand interface, where the
// donor-cell velocity is not the van Leer one (1e-10 -> 4e-5 of the peak within two cycles, 1e-3
// after 75 cycles). The limiter now blends continuously: the two runs differ at round-off level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/cycle.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro::Hydro;

/// One column of the state: its values over the cells (or nodes).
using Column = std::vector<double>;

std::vector<std::pair<std::string, Column>> columns_of(const Hydro& h) {
  const ver::hydro::State& s = h.state;
  std::vector<std::pair<std::string, Column>> out{{"u", s.u}, {"q", s.q}};
  for (int k = 0; k < h.nmat(); ++k) {
    const ver::hydro::MaterialField& f = s.mats[k];
    Column sxx(static_cast<std::size_t>(s.cells));
    for (int j = 0; j < s.cells; ++j) sxx[j] = f.s[6 * j];
    const std::string m = h.materials[k].name;
    for (auto& [name, col] : std::vector<std::pair<std::string, Column>>{
             {"vol", f.vol}, {"rho", f.rho}, {"e", f.e}, {"p", f.p}, {"T", f.T}, {"sxx", sxx}})
      out.emplace_back(name + "_" + m, col);
  }
  return out;
}

/// The largest difference between the two runs' columns, relative to the column's peak.
double largest_relative_difference(const Hydro& a, const Hydro& b, std::string& where) {
  const auto ca = columns_of(a), cb = columns_of(b);
  double worst = 0.0;
  for (std::size_t c = 0; c < ca.size(); ++c) {
    const Column &x = ca[c].second, &y = cb[c].second;
    double peak = 0.0, diff = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      peak = std::max({peak, std::abs(x[j]), std::abs(y[j])});
      diff = std::max(diff, std::abs(x[j] - y[j]));
    }
    if (peak > 0.0 && diff / peak > worst) {
      worst = diff / peak;
      where = ca[c].first;
    }
  }
  return worst;
}

TEST(HydroRemapRoundOff, TwoRunsOneIn1e12ApartStayWithin1e6OfTheirPeaks) {
  ver::test::CopperOnSand d;  // 1 km/s copper on 0.4 g/cm3 sand, 0.005 cm cells (the series')
  d.velocity = 1.0e5;
  d.cells = 320;
  d.tstop = 3.0e-7;  // about 100 cycles: the reflected shock is some 8 cells into the copper
  Hydro a = ver::test::make(ver::test::copper_on_sand_deck(d));
  d.velocity = 1.0e5 * (1.0 + 1e-12);
  Hydro b = ver::test::make(ver::test::copper_on_sand_deck(d));
  double worst = 0.0;
  std::string where;
  ver::hydro::State snap_a, snap_b;
  while (a.state.t < d.tstop && b.state.t < d.tstop) {  // the steps differ at round-off
    ver::hydro::run_cycle(a, d.tstop, snap_a);
    ver::hydro::run_cycle(b, d.tstop, snap_b);
    std::string w;
    const double r = largest_relative_difference(a, b, w);
    if (r > worst) {
      worst = r;
      where = w + " at cycle " + std::to_string(a.state.cycle);
    }
  }
  std::printf("%ld cycles; largest difference %.3e of a column's peak (%s)\n", a.state.cycle, worst,
              where.c_str());
  EXPECT_GT(a.state.cycle, 50);
  EXPECT_LT(worst, 1e-6) << where;
}

}  // namespace
