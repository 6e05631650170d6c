// Copper verification of the host (Lagrangian mode): a steady shock with Us = C0 + s up within
// 1 %, symmetric copper-on-copper impact giving up = U0 / 2 (with and without strength), mass
// conserved exactly and a small total-energy balance.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/cycle/kick.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

std::string impact_deck(const std::string& mode, bool strength, int cells, double u0) {
  return fmt::format(R"(
control
  tstop = 4e-6  cfl = 0.5  mode = {}
endcontrol
mesh
  x0 = 0.0  x1 = 5.0  cells = {}
endmesh
eos
  mat1 mgrun copper
endeos
epdata
  {}
endepdata
diatom
  package flyer
    material 1  x 0.0 2.0  density 8.93  velocity {}
  endpackage
  package target
    material 1  x 2.0 5.0  density 8.93
  endpackage
enddiatom
boundary
  left free
  right free
endboundary
)",
                     mode, cells, strength ? "matep 1 sg copper" : "", u0);
}

/// Position of the rightmost crossing of p = level (linear between cell centres).
double shock_position(const ver::hydro::Hydro& h, double level) {
  const auto x = ver::test::centres(h);
  const auto& p = h.state.mats[0].p;
  for (int j = h.state.cells - 2; j >= 0; --j)
    if (p[j] >= level && p[j + 1] < level)
      return x[j] + (level - p[j]) / (p[j + 1] - p[j]) * (x[j + 1] - x[j]);
  return -1.0;
}

/// The cell whose centre is nearest to x.
int cell_at(const ver::hydro::Hydro& h, double x) {
  const auto c = ver::test::centres(h);
  int best = 0;
  for (int j = 0; j < h.state.cells; ++j)
    if (std::abs(c[j] - x) < std::abs(c[best] - x)) best = j;
  return best;
}

TEST(HydroCopper, SteadyShockFollowsTheLinearUsUp) {
  const double u0 = 2.0e5;  // 2 km/s
  ver::hydro::Hydro h = ver::test::make(impact_deck("lagrangian", false, 1000, u0));
  ver::test::run_to(h, 1e-6);
  const double p_behind = h.state.mats[0].p[cell_at(h, 2.3)];
  const double x1 = shock_position(h, 0.5 * p_behind);
  ver::test::run_to(h, 3e-6);
  const double x2 = shock_position(h, 0.5 * p_behind);
  const auto u = ver::hydro::velocity_now(h);
  const double x_interface = h.state.x[400];  // node 400: between flyer and target
  const int behind = cell_at(h, 0.5 * (x_interface + x2));
  const double up = 0.5 * (u[behind] + u[behind + 1]);
  const double us = (x2 - x1) / 2e-6;
  const double expect = 3.94e5 + 1.49 * up;
  std::printf("copper: up = %.4f km/s, Us = %.4f km/s, C0 + s up = %.4f km/s, p = %.2f GPa\n",
              up / 1e5, us / 1e5, expect / 1e5, p_behind / 1e10);
  EXPECT_NEAR(up, 0.5 * u0, 0.005 * u0);
  EXPECT_NEAR(us, expect, 0.01 * expect);
  EXPECT_NEAR(p_behind, 8.93 * us * up, 0.01 * p_behind);  // Rankine-Hugoniot momentum
}

class SymmetricImpact : public ::testing::TestWithParam<bool> {};

TEST_P(SymmetricImpact, InterfaceMovesAtHalfTheImpactVelocity) {
  const double u0 = 1.0e5;
  ver::hydro::Hydro h = ver::test::make(impact_deck("lagrangian", GetParam(), 500, u0));
  const double m0 = ver::hydro::totals(h).mass;
  ver::test::run_to(h, 2e-6);
  const auto u = ver::hydro::velocity_now(h);
  const double interface = u[200];  // the node between flyer and target
  std::printf("strength %d: interface u = %.5f km/s\n", GetParam() ? 1 : 0, interface / 1e5);
  EXPECT_NEAR(interface, 0.5 * u0, 0.005 * u0);
  const ver::hydro::BalanceReport b = ver::hydro::balance(h);
  EXPECT_EQ(b.now.mass, m0);  // Lagrangian: every cell keeps its mass exactly
  EXPECT_LT(std::abs(b.energy_error), 2e-3) << b.energy_error;
  std::printf("energy balance %.3e of the initial kinetic energy\n", b.energy_error);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutStrength, SymmetricImpact, ::testing::Values(false, true));

}  // namespace
