// Hugoniots of the porous sand (PTE) and of the solid alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "eos_module/equilibrium.hpp"
#include "eos_module/hugoniot.hpp"
#include "sand_constants.hpp"

namespace ver::eos {
namespace {

using test::sand;

HugoniotOrigin pte_origin() {
  return origin(sand(), HugoniotKind::kPte, test::kRho0, test::kC0);
}
HugoniotOrigin solid_origin() {
  return origin(sand(), HugoniotKind::kSolid, 0.0, 0.0);
}

void expect_rankine_hugoniot(const HugoniotPoint& h, const HugoniotOrigin& o) {
  const double p0 = test::kP0, v0 = 1.0 / o.rho0, v = 1.0 / h.rho;
  EXPECT_NEAR(o.rho0 * h.Us, h.rho * (h.Us - h.up), 1e-12 * o.rho0 * h.Us);  // mass
  EXPECT_NEAR(h.p - p0, o.rho0 * h.Us * h.up, 1e-12 * h.p);                  // momentum
  EXPECT_NEAR(h.e, 0.5 * (h.p + p0) * (v0 - v), 1e-12 * h.p * v0);           // energy
}

TEST(Hugoniot, RankineHugoniotConditionsHold) {
  for (const HugoniotOrigin& o : {pte_origin(), solid_origin()}) {
    for (const HugoniotPoint& h : hugoniot(sand(), o, 0.01, 60.0, 25)) {
      ASSERT_EQ(h.status, EosStatus::kOk) << h.p;
      expect_rankine_hugoniot(h, o);
    }
  }
}

TEST(Hugoniot, PtePointsAreThePteStateOfTheirDensityAndEnergy) {
  const auto k = sand();
  for (const HugoniotPoint& h : hugoniot(k, pte_origin(), 0.01, 60.0, 9)) {
    const EquilibriumPoint q = pte_state(k, h.rho, h.e, test::kC0);
    ASSERT_EQ(q.status, EosStatus::kOk);
    EXPECT_NEAR(q.state.mix.p / h.p, 1.0, 1e-10) << h.p;
    EXPECT_NEAR(q.state.mix.T / h.T, 1.0, 1e-10) << h.p;
    EXPECT_NEAR(q.isv.theta / h.theta, 1.0, 1e-9) << h.p;
  }
}

TEST(Hugoniot, PorousSandIsAnomalous) {
  // Report 5.2, Fig. 2: behind the shock the density first rises with pressure, peaks, then
  // falls (the solid's thermal pressure outgrows the compaction gain).
  const auto pts = hugoniot(sand(), pte_origin(), 0.01, 60.0, 120);
  const auto peak = std::max_element(pts.begin(), pts.end(),
                                     [](const auto& a, const auto& b) { return a.rho < b.rho; });
  ASSERT_NE(peak, pts.begin());
  ASSERT_NE(peak, pts.end() - 1);
  EXPECT_GT(peak->rho, pts.front().rho);
  EXPECT_LT(pts.back().rho, 0.9 * peak->rho);
  for (auto it = pts.begin(); it + 1 != pts.end(); ++it) {  // single hump
    if (it < peak) {
      EXPECT_LT(it->rho, (it + 1)->rho) << it->p;
    } else {
      EXPECT_GT(it->rho, (it + 1)->rho) << it->p;
    }
  }
}

TEST(Hugoniot, SolidIsNormal) {
  const auto pts = hugoniot(sand(), solid_origin(), 0.01, 60.0, 120);
  for (auto it = pts.begin(); it + 1 != pts.end(); ++it) {
    EXPECT_LT(it->rho, (it + 1)->rho) << it->p;
    EXPECT_LT(it->Us, (it + 1)->Us) << it->p;
  }
  // Weak-shock limit: Us -> the bulk sound speed a0 of the solid.
  const HugoniotPoint weak = hugoniot_point(sand(), solid_origin(), 1e-3);
  EXPECT_NEAR(weak.Us / sand().solid.a0, 1.0, 1e-3);
}

TEST(Hugoniot, HighPressureLimitOfThePorousSand) {
  // Strong shocks into a porous solid of Grueneisen gamma tend to rho0 (gamma + 2) / gamma
  // (Zel'dovich); the gas mass fraction is negligible. At 1e4 GPa we are close to it.
  const double gamma = sand().solid.gamma;
  const HugoniotPoint h = hugoniot_point(sand(), pte_origin(), 1e4);
  ASSERT_EQ(h.status, EosStatus::kOk);
  EXPECT_NEAR(h.rho / (test::kRho0 * (gamma + 2.0) / gamma), 1.0, 0.15);
}

TEST(Hugoniot, BadPressuresAreReported) {
  EXPECT_EQ(hugoniot_point(sand(), pte_origin(), 0.5 * test::kP0).status, EosStatus::kBadInput);
  EXPECT_EQ(hugoniot_point(sand(), pte_origin(), std::nan("")).status, EosStatus::kBadInput);
  EXPECT_TRUE(hugoniot(sand(), pte_origin(), 1.0, 0.1, 10).empty());
}

}  // namespace
}  // namespace ver::eos
