// The 1D plate impact reproduced by the 2D host in a planar strip (docs/host2d.md section 11), a
// coarse short version of tools/hydro2d_plate.py: copper (Mie-Grueneisen, Steinberg-Guinan) at
// 3 km/s from an inflow side onto 0.4 g/cm3 sand (VER through the hooks), 80 cells along the
// strip in both hosts, Lagrangian, 2 cells across the strip between walls, the 1D host's
// viscosity (qquad 2, qlin 0.2, no limiter: `limiter = off`). The sand's density
// and normal stress -p + s_zz (1D: -p + s_xx), cell by cell (the same Lagrangian mass element),
// agree: the mean absolute difference over the sand's cells within 1 % of the jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver_stub/hydro2d/cycle/balance2d.hpp"
#include "driver_stub/hydro2d/cycle/cycle2d.hpp"
#include "driver_stub/hydro2d/cycle/host2d.hpp"
#include "driver_stub/hydro2d/input/deck2d.hpp"
#include "tests/test_hydro2d_support.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

constexpr double kTstop = 1.2e-6;

std::string strip_deck(int nz, double tstop, const std::string& mode) {
  return fmt::format(R"(
control
  tstop = {}  cfl = 0.5  mode = {}  qquad = 2.0  qlin = 0.2  limiter = off
endcontrol
mesh
  geometry = planar  r1 = 0.02  nr = 2  z1 = 1.6  nz = {}
  rlow = wall  rhigh = wall  zhigh = free
  zlow = inflow material 1 density 8.93 velocity 3.0e5
endmesh
{}diatom
  package flyer
    material 1  box 0.0 0.02 0.0 0.6  density 8.93  velocity 0.0 3.0e5
  endpackage
  package sand
    material 2  box 0.0 0.02 0.6 1.6  density 0.4
  endpackage
enddiatom
)",
                     tstop, mode, nz, ver::test2d::copper_sand_blocks());
}

/// Mean absolute difference in % of the 1D jump.
double mad_percent(const std::vector<double>& one, const std::vector<double>& two) {
  const auto [lo, hi] = std::minmax_element(one.begin(), one.end());
  double sum = 0.0;
  for (std::size_t k = 0; k < one.size(); ++k) sum += std::abs(two[k] - one[k]);
  return 100.0 * sum / static_cast<double>(one.size()) / (*hi - *lo);
}

/// The sand's density and normal stress of both hosts, row j of the strip (the mean of its
/// cells) against the 1D cell j, over the cells the sand fills in both (all of its cells in
/// Lagrangian mode; in Eulerian mode the cells with a sand fraction above 0.999 in both, so
/// the mixed cells at the contact are left out).
void compare(const std::string& mode, double& rho_mad, double& sig_mad) {
  ver::test::CopperOnSand d;
  d.mode = mode;
  d.tstop = kTstop;
  d.control = "qquad = 2.0  qlin = 0.2";
  auto one = ver::test::make(ver::test::copper_on_sand_deck(d));
  ver::test::run_to(one, kTstop);
  const auto deck = ver::hydro2d::parse_deck2d(strip_deck(d.cells, kTstop, mode), "strip.in");
  auto two = ver::hydro2d::make_host2d(ver::hydro2d::setup_of(deck, ver::test::kVpFile));
  ASSERT_EQ(two.setup.control.eulerian, mode == "eulerian");
  ver::hydro2d::advance2d(two, kTstop);
  EXPECT_EQ(two.state.counters.retries, 0);  // no cycle cut (one.state's: the 1D host's)
  std::printf("%s: %ld cycles (1D host %ld)\n", mode.c_str(), two.state.cycle, one.state.cycle);
  const auto& s1 = one.state;
  const auto& s2 = two.state;
  const int nr = s2.mesh.nr;
  const bool eulerian = mode == "eulerian";
  const auto fraction = [](const auto& mats, int c) {
    double all = 0.0;
    for (const auto& f : mats) all += f.present(c) ? f.vol[c] : 0.0;
    return all > 0.0 ? mats[1].vol[c] / all : 0.0;
  };
  std::vector<double> rho1, rho2, sig1, sig2;
  for (int j = 0; j < s1.cells; ++j) {
    const auto& f1 = s1.mats[1];
    if (!f1.present(j)) continue;
    if (eulerian) {
      bool pure = fraction(s1.mats, j) > 0.999;
      for (int i = 0; i < nr; ++i)
        pure = pure && s2.mats[1].present(j * nr + i) && fraction(s2.mats, j * nr + i) > 0.999;
      if (!pure) continue;
    }
    ASSERT_TRUE(s2.mats[1].present(j * nr)) << "row " << j;
    rho1.push_back(f1.rho[j]);
    sig1.push_back(-f1.p[j] + f1.s[6 * j]);
    double rho = 0.0, sig = 0.0;
    for (int i = 0; i < nr; ++i) {
      const int c = j * nr + i;
      rho += s2.mats[1].rho[c] / nr;
      sig += (-s2.mats[1].p[c] + s2.mats[1].s[6 * c + 1]) / nr;
    }
    rho2.push_back(rho);
    sig2.push_back(sig);
  }
  // the sand's 50 cells; in Eulerian mode the compacted sand fills fewer (32 pure ones here)
  ASSERT_GT(rho1.size(), eulerian ? 25u : 40u);
  EXPECT_GT(*std::max_element(rho1.begin(), rho1.end()), 0.8);  // the shock is in the sand
  rho_mad = mad_percent(rho1, rho2);
  sig_mad = mad_percent(sig1, sig2);
  EXPECT_LT(std::abs(ver::hydro2d::energy_error(s2)), 1e-6);  // the 2D host's balance
}

/// The strip in `mode` against the 1D host: printed, recorded and within 1 % of the jump.
void expect_strip_within_one_percent(const char* mode) {
  double rho_mad = 0.0, sig_mad = 0.0;
  compare(mode, rho_mad, sig_mad);
  std::printf("%s strip against 1D: rho %.3f %%, sigma %.3f %% of the jump\n", mode, rho_mad,
              sig_mad);
  testing::Test::RecordProperty("rho_mad_percent", std::to_string(rho_mad));
  testing::Test::RecordProperty("sigma_mad_percent", std::to_string(sig_mad));
  EXPECT_LT(rho_mad, 1.0);
  EXPECT_LT(sig_mad, 1.0);
}

TEST(Hydro2dPlate, ThePlanarStripReproducesTheOneDimensionalPlateImpact) {
  expect_strip_within_one_percent("lagrangian");
}

// Eulerian mode: the 2D remap (an inflow side feeding its edge) conserves the strip's energy
// to 1e-6 (asserted in compare) and its sand profiles are within 1 % of the jump of the 1D
// host's Eulerian run: 0.70 % (density) and 0.76 % (stress) (docs/host2d.md section 11; before
// the thin flux strips of sweep_partition.cpp were handled, three cycles failed on "an empty
// flux strip" and were cut, 154 cycles instead of 135, and the figures were 1.2 % and 3.2 %).
TEST(Hydro2dPlate, TheEulerianStripConservesEnergyAndAgreesWithTheOneDimensionalRun) {
  expect_strip_within_one_percent("eulerian");
}

}  // namespace
