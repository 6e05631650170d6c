// Boundary conditions: a transmissive side lets a shock leave without a reflection; an inflow
// side acts as a semi-infinite slab of the inflow state (the rarefaction from the rear never
// comes), a free side releases the pressure; a wall reflects, and a slab started against it is
// the mirror half of a symmetric impact.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/cycle/kick.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

/// A slab of the copper package: x in [lo, hi] cm at velocity u cm/s.
struct Slab {
  double lo, hi, u;
};

/// Copper slabs on the mesh [x0, x1] cm of `cells` cells; `sg`: with Steinberg-Guinan strength.
std::string copper_deck(const std::string& mode, double x0, double x1, int cells, double tstop,
                        const std::vector<Slab>& slabs, const std::string& left,
                        const std::string& right, bool sg) {
  std::string packages;
  for (std::size_t k = 0; k < slabs.size(); ++k)
    packages += fmt::format(
        "  package p{}\n    material 1  x {} {}  density 8.93  velocity {}\n  endpackage\n", k,
        slabs[k].lo, slabs[k].hi, slabs[k].u);
  return fmt::format(R"(
control
  tstop = {}  cfl = 0.5  mode = {}
endcontrol
mesh
  x0 = {}  x1 = {}  cells = {}
endmesh
eos
  mat1 mgrun copper
endeos
{}diatom
{}enddiatom
boundary
  left {}
  right {}
endboundary
)",
                     tstop, mode, x0, x1, cells,
                     sg ? "epdata\n  matep 1 sg copper\nendepdata\n" : "", packages, left, right);
}

/// A 0.2 km/s copper flyer on [0, flyer_end] cm against copper at rest up to 2 cm, 400 cells.
std::string copper(const std::string& mode, const std::string& left, const std::string& right,
                   double flyer_end) {
  return copper_deck(mode, 0.0, 2.0, 400, 1e-5, {{0.0, flyer_end, 2.0e4}, {flyer_end, 2.0, 0.0}},
                     left, right, false);
}

/// Mean pressure of the cells in [a, b] (cm).
double mean_pressure(const ver::hydro::Hydro& h, double a, double b) {
  const auto x = ver::test::centres(h);
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j < h.state.cells; ++j)
    if (x[j] >= a && x[j] <= b) {
      sum += h.state.mats[0].p[j];
      ++n;
    }
  return n > 0 ? sum / n : 0.0;
}

class Boundaries : public ::testing::TestWithParam<const char*> {};

TEST_P(Boundaries, TransmissiveLetsTheShockOut) {
  // 0.2 km/s copper on copper: p = rho0 (C0 + s up) up = 3.6 GPa behind both shocks
  const double up = 1e4, p_shock = 8.93 * (3.94e5 + 1.49 * up) * up;
  ver::hydro::Hydro h = ver::test::make(copper(GetParam(),
                                               "inflow material 1 density 8.93 "
                                               "velocity 2.0e4",
                                               "transmissive", 1.0));
  ver::test::run_to(h, 3e-6);  // the right-going shock has left through x = 2 at 2.5 us
  const double p = mean_pressure(h, 1.5, 1.95);
  EXPECT_NEAR(p, p_shock, 0.03 * p_shock) << "reflected from the transmissive side";
  const auto u = ver::hydro::velocity_now(h);
  EXPECT_NEAR(u[h.state.cells - 5], up, 0.03 * up);
}

TEST_P(Boundaries, InflowHoldsThePressureFreeReleasesIt) {
  const double up = 1e4, p_shock = 8.93 * (3.94e5 + 1.49 * up) * up;
  // the flyer is 0.5 cm: its left-going shock reaches x = 0 at about 1.2 us; a free rear sends
  // the rarefaction back to the contact by about 2.5 us
  ver::hydro::Hydro in = ver::test::make(
      copper(GetParam(), "inflow material 1 density 8.93 velocity 2.0e4", "wall", 0.5));
  ver::hydro::Hydro fr = ver::test::make(copper(GetParam(), "free", "wall", 0.5));
  ver::test::run_to(in, 2.8e-6);
  ver::test::run_to(fr, 2.8e-6);
  const double contact = 0.5 + up * 2.8e-6;
  const double p_in = mean_pressure(in, contact - 0.1, contact + 0.1);
  const double p_free = mean_pressure(fr, contact - 0.1, contact + 0.1);
  EXPECT_NEAR(p_in, p_shock, 0.05 * p_shock);
  EXPECT_LT(p_free, 0.3 * p_shock);
}

TEST_P(Boundaries, WallReflectsTheShock) {
  ver::hydro::Hydro h = ver::test::make(copper(GetParam(), "free", "wall", 1.5));
  ver::test::run_to(h, 2.0e-6);  // the right shock (4 km/s) reflects at x = 2 at about 1.2 us
  const auto u = ver::hydro::velocity_now(h);
  EXPECT_EQ(u[h.state.cells], 0.0);
  const double up = 1e4, p_shock = 8.93 * (3.94e5 + 1.49 * up) * up;
  EXPECT_GT(mean_pressure(h, 1.9, 1.99), 1.8 * p_shock);  // doubled by the reflection
}

TEST(WallStart, SlabStartedAgainstAWallIsHalfASymmetricImpact) {
  // 4 km/s copper onto a wall, Lagrangian: the wall is the mirror plane of two slabs meeting at
  // 4 km/s each, so the two runs must agree cell for cell and in the energy balance. (Eulerian,
  // the free rear of a slab leaving the mesh loses kinetic energy in the remap, 3 %, on both.)
  // (Before the set-up stopped the wall node, the first step was chosen with the wall cell not yet
  // compressing and crushed it by a third; the energy balance was +3.8e-3 on 100 cells, first order
  // in dx.)
  ver::hydro::Hydro wall = ver::test::make(
      copper_deck("lagrangian", 0.0, 1.0, 100, 2e-6, {{0.0, 1.0, -4e5}}, "wall", "free", true));
  ver::hydro::Hydro pair =
      ver::test::make(copper_deck("lagrangian", -1.0, 1.0, 200, 2e-6,
                                  {{-1.0, 0.0, 4e5}, {0.0, 1.0, -4e5}}, "free", "free", true));
  EXPECT_EQ(ver::hydro::velocity_now(wall)[0], 0.0);
  ver::test::run_to(wall, 2e-6);
  ver::test::run_to(pair, 2e-6);
  EXPECT_EQ(wall.state.cycle, pair.state.cycle);
  const ver::hydro::BalanceReport bw = ver::hydro::balance(wall), bp = ver::hydro::balance(pair);
  EXPECT_NEAR(bw.energy_error, bp.energy_error, 1e-12);
  EXPECT_LT(std::abs(bw.energy_error), 1e-4);
  const std::vector<double> rw = ver::test::densities(wall), rp = ver::test::densities(pair);
  for (int j = 0; j < 100; ++j) EXPECT_NEAR(rw[j], rp[100 + j], 1e-9 * rp[100 + j]) << j;
}

INSTANTIATE_TEST_SUITE_P(BothModes, Boundaries, ::testing::Values("lagrangian", "eulerian"));

}  // namespace
