// The Eulerian remap: a contact between two gases carried at constant velocity stays sharp
// (1D interface tracking: at most one mixed cell) and lands where it should; every material's
// mass, the momentum and the volume fractions stay consistent; a free surface leaves void
// behind it and mass leaving or entering the mesh is counted in the balance.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/cycle/kick.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

std::string contact_deck(const std::string& left, const std::string& right) {
  return fmt::format(R"(
control
  tstop = 0.5  cfl = 0.5  mode = eulerian
endcontrol
mesh
  x0 = 0.0  x1 = 2.0  cells = 200
endmesh
eos
  mat1 ideal light GAMMA = 1.4 CV = 1.0
  mat2 ideal heavy GAMMA = 1.4 CV = 1.0
endeos
diatom
  package a
    material 1  x 0.0 0.5  density 1.0  pressure 1.0  velocity 1.0
  endpackage
  package b
    material 2  x 0.5 2.0  density 4.0  pressure 1.0  velocity 1.0
  endpackage
enddiatom
boundary
  left {}
  right {}
endboundary
)",
                     left, right);
}

TEST(HydroRemap, ContactStaysSharpAndMoves) {
  ver::hydro::Hydro h = ver::test::make(
      contact_deck("inflow material 1 density 1.0 pressure 1.0 velocity 1.0", "transmissive"));
  const double m0 = ver::hydro::totals(h).mass;
  ver::test::run_to(h, 0.5);
  const auto& a = h.state.mats[0];
  const auto& b = h.state.mats[1];
  int mixed = 0;
  double light = 0.0;
  for (int j = 0; j < h.state.cells; ++j) {
    const double v = h.state.x[j + 1] - h.state.x[j];
    const double fa = a.vol[j] / v, fb = b.vol[j] / v;
    EXPECT_NEAR(fa + fb, 1.0, 1e-12) << j;
    if (fa > 1e-9 && fb > 1e-9) ++mixed;
    light += a.vol[j];
  }
  EXPECT_LE(mixed, 1);
  EXPECT_NEAR(light, 0.5 + 0.5 * 1.0, 1e-3);  // the contact moved from 0.5 to 1.0
  // uniform pressure and velocity are kept
  const auto u = ver::hydro::velocity_now(h);
  for (int j = 0; j < h.state.cells; ++j) {
    const double p = a.present(j) ? a.p[j] : b.p[j];
    EXPECT_NEAR(p, 1.0, 1e-3) << j;
    EXPECT_NEAR(u[j], 1.0, 1e-3) << j;
  }
  const ver::hydro::BalanceReport bal = ver::hydro::balance(h);
  EXPECT_LT(std::abs(bal.mass_error), 1e-13);
  EXPECT_NEAR(h.state.balance.mass_in, 0.5 * 1.0, 1e-9);   // rho u t of the inflow
  EXPECT_NEAR(h.state.balance.mass_out, 0.5 * 4.0, 1e-9);  // the heavy gas leaving
  EXPECT_GT(ver::hydro::totals(h).mass, 0.0);
  (void)m0;
}

TEST(HydroRemap, FreeSurfaceLeavesVoid) {
  // a copper slab at zero pressure coasting at 100 m/s between void regions
  ver::hydro::Hydro h = ver::test::make(R"(
control
  tstop = 2e-5  cfl = 0.5  mode = eulerian
endcontrol
mesh
  x0 = 0.0  x1 = 2.0  cells = 200
endmesh
eos
  mat1 mgrun copper
endeos
diatom
  package slab
    material 1  x 0.0 1.0  density 8.93  velocity 1.0e4
  endpackage
enddiatom
boundary
  left free
  right wall
endboundary
)");
  const double m0 = ver::hydro::totals(h).mass;
  ver::test::run_to(h, 2e-5);  // moved by 0.2 cm
  const auto& f = h.state.mats[0];
  double filled = 0.0, lo = 1e9, hi = -1e9;
  int mixed = 0;
  for (int j = 0; j < h.state.cells; ++j) {
    const double v = h.state.x[j + 1] - h.state.x[j];
    const double vf = f.vol[j] / v;
    if (vf > 1e-9 && vf < 1 - 1e-9) ++mixed;
    if (vf > 0.0) {
      lo = std::min(lo, h.state.x[j] + (1 - vf) * v);  // the rear: void on its left
      hi = std::max(hi, h.state.x[j]);
    }
    filled += f.vol[j];
  }
  EXPECT_LE(mixed, 2);
  EXPECT_NEAR(lo, 0.2, 0.01);
  EXPECT_NEAR(hi, 1.2, 0.02);
  EXPECT_NEAR(filled, 1.0, 1e-6);
  EXPECT_EQ(h.state.balance.mass_out, 0.0);
  EXPECT_LT(std::abs(ver::hydro::totals(h).mass - m0), 1e-13 * m0);
}

}  // namespace
