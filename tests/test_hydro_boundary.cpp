// Boundary conditions: a transmissive side lets a shock leave without a reflection; an inflow
// side acts as a semi-infinite slab of the inflow state (the rarefaction from the rear never
// comes), a free side releases the pressure; a wall reflects.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "driver_stub/hydro/kick.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

std::string copper(const std::string& mode, const std::string& left, const std::string& right,
                   double flyer_end) {
  return fmt::format(R"(
control
  tstop = 1e-5  cfl = 0.5  mode = {}
endcontrol
mesh
  x0 = 0.0  x1 = 2.0  cells = 400
endmesh
eos
  mat1 mgrun copper
endeos
diatom
  package flyer
    material 1  x 0.0 {}  density 8.93  velocity 2.0e4
  endpackage
  package target
    material 1  x {} 2.0  density 8.93
  endpackage
enddiatom
boundary
  left {}
  right {}
endboundary
)",
                     mode, flyer_end, flyer_end, left, right);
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

INSTANTIATE_TEST_SUITE_P(BothModes, Boundaries, ::testing::Values("lagrangian", "eulerian"));

}  // namespace
