// Sod's shock tube in both modes: the L1 error of the density against the exact solution falls
// with resolution; mass is conserved to round-off; the total energy balance is small (Eulerian:
// with DeBar's correction, tests/test_hydro_remap_energy.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

std::string sod_deck(const std::string& mode, int cells) {
  std::ifstream in(ver::test::kDeckDir + "/sod.in");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    text.replace(at, a.size(), b);
  };
  replace("mode = lagrangian", "mode = " + mode);
  replace("cells = 200", "cells = " + std::to_string(cells));
  return text;
}

double l1_error(const std::string& mode, int cells, double* mass_error, double* energy_error) {
  ver::hydro::Hydro h = ver::test::make(sod_deck(mode, cells));
  ver::test::run_to(h, 0.2);
  const ver::test::ExactRiemann exact(1.4, 1.0, 0.0, 1.0, 0.125, 0.0, 0.1);
  const auto x = ver::test::centres(h);
  const auto rho = ver::test::densities(h);
  double err = 0.0;
  for (int j = 0; j < h.state.cells; ++j)
    err += std::abs(rho[j] - exact.density((x[j] - 0.5) / 0.2)) * (h.state.x[j + 1] - h.state.x[j]);
  const ver::hydro::BalanceReport b = ver::hydro::balance(h);
  if (mass_error) *mass_error = b.mass_error;
  if (energy_error) *energy_error = b.energy_error;
  return err;
}

class Sod : public ::testing::TestWithParam<const char*> {};

TEST_P(Sod, L1ErrorFallsWithResolution) {
  double previous = 1e9;
  for (const int cells : {100, 200, 400}) {
    double dm = 0.0, de = 0.0;
    const double err = l1_error(GetParam(), cells, &dm, &de);
    std::printf("Sod %s %d cells: L1(rho) = %.5f, mass balance %.2e, energy balance %.2e\n",
                GetParam(), cells, err, dm, de);
    EXPECT_LT(err, 0.8 * previous) << cells;
    EXPECT_LT(err, 0.02);
    EXPECT_LT(std::abs(dm), 1e-13);
    EXPECT_LT(std::abs(de), 2.5e-4);  // Eulerian: the remap returns its kinetic-energy loss
    previous = err;
  }
}

INSTANTIATE_TEST_SUITE_P(BothModes, Sod, ::testing::Values("lagrangian", "eulerian"));

TEST(SodEnergyForm, CentredBalancesBetterThanExplicit) {
  double de_centred = 0.0, de_explicit = 0.0;
  const double centred = l1_error("lagrangian", 200, nullptr, &de_centred);
  std::string text = sod_deck("lagrangian", 200);
  text.replace(text.find("progress"), 0, "energy = explicit  ");
  ver::hydro::Hydro h = ver::test::make(text);
  ver::test::run_to(h, 0.2);
  de_explicit = ver::hydro::balance(h).energy_error;
  std::printf("energy balance: centred %.2e, explicit %.2e (L1 centred %.5f)\n", de_centred,
              de_explicit, centred);
  EXPECT_LT(std::abs(de_centred), std::abs(de_explicit));
}

}  // namespace
