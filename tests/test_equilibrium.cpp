// PTE and PE equilibrium states at given density and energy.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eos_module/equilibrium.hpp"
#include "sand_constants.hpp"

namespace ver::eos {
namespace {

using test::kC0;
using test::sand;

TEST(Pte, ReferenceStateIsItsOwnEquilibrium) {
  const EquilibriumPoint q = pte_state(sand(), test::kRho0, 0.0, kC0);
  ASSERT_EQ(q.status, EosStatus::kOk);
  EXPECT_NEAR(q.isv.theta / test::kTheta0, 1.0, 1e-12);
  EXPECT_NEAR(q.state.mix.T / test::kT0, 1.0, 1e-12);
  EXPECT_NEAR(q.state.mix.p, test::kP0, 1e-12);
  EXPECT_NEAR(q.isv.chi, 0.0, 1e-15);
}

TEST(Pte, StatesAreInPressureAndTemperatureEquilibrium) {
  const auto k = sand();
  for (double rho : {0.3, 0.4, 1.0, 2.0, 2.6, 3.0}) {
    for (double e : {0.0, 0.05, 1.0, 10.0, 60.0}) {
      const EquilibriumPoint q = pte_state(k, rho, e, kC0);
      ASSERT_EQ(q.status, EosStatus::kOk) << rho << " " << e << " " << describe(q.status);
      const MixturePoint& m = q.state;
      // Conditioning of the balance at the solve's resolution 1e-15 in ln(rho2): the solid
      // pressure moves by K ~ 44 GPa per unit (1e-13 GPa near ambient), the gas pressure by
      // 1/theta relative per unit (theta ~ 1e-3 when compacted).
      const double tol = std::abs(m.solid.p) * (1e-12 + 1e-15 / q.isv.theta) + 1e-13;
      EXPECT_NEAR(m.gas.p, m.solid.p, tol) << rho << " " << e;
      EXPECT_NEAR(m.gas.T / m.solid.T, 1.0, 1e-12) << rho << " " << e;
      EXPECT_NEAR(m.e, e, 1e-12 * (std::abs(e) + 1.0));
      EXPECT_GT(q.isv.theta, 0.0);
      EXPECT_LT(q.isv.theta, 1.0);
    }
  }
}

TEST(Pte, VeryHotStatesHaveAnEquilibrium) {
  // Strong shocks: e of ~1e3 (km/s)^2 exceeds the cold energy of the solid even at 1000 times
  // its reference density, so the T > 0 window reaches the end of the search range.
  const auto k = sand();
  for (double e : {800.0, 982.869, 5000.0}) {
    const EquilibriumPoint q = pte_state(k, 1.87174, e, kC0);
    ASSERT_EQ(q.status, EosStatus::kOk) << e << " " << describe(q.status);
    EXPECT_NEAR(q.state.gas.T / q.state.solid.T, 1.0, 1e-10);
    EXPECT_GT(q.state.mix.T, 1e6);
  }
}

TEST(Pe, MatchesPteWhenGivenThePteEntropySplit) {
  const auto k = sand();
  for (double rho : {0.4, 1.5, 2.5}) {
    for (double e : {0.01, 1.0, 20.0}) {
      const EquilibriumPoint pte = pte_state(k, rho, e, kC0);
      ASSERT_EQ(pte.status, EosStatus::kOk);
      MixtureIsv isv = pte.isv;
      isv.theta = 0.5;  // ignored by pe_state
      const EquilibriumPoint pe = pe_state(k, rho, e, isv);
      ASSERT_EQ(pe.status, EosStatus::kOk) << rho << " " << e;
      EXPECT_NEAR(pe.isv.theta / pte.isv.theta, 1.0, 1e-10) << rho << " " << e;
      EXPECT_NEAR(pe.state.mix.T / pte.state.mix.T, 1.0, 1e-10);
    }
  }
}

TEST(Pe, HotGasHoldsThePoresOpen) {
  // At the same (rho, e), a gas holding more of the entropy (chi > 0) is hotter and takes a
  // larger volume fraction in pressure equilibrium.
  const auto k = sand();
  const double rho = 1.0, e = 2.0;
  const EquilibriumPoint pte = pte_state(k, rho, e, kC0);
  ASSERT_EQ(pte.status, EosStatus::kOk);
  MixtureIsv hot = pte.isv;
  hot.chi += 2.0 * kC0 * k.gas.cv * std::log(4.0);  // raises T1 by about a factor 4
  const EquilibriumPoint pe = pe_state(k, rho, e, hot);
  ASSERT_EQ(pe.status, EosStatus::kOk);
  EXPECT_GT(pe.state.gas.T, 2.0 * pe.state.solid.T);
  EXPECT_GT(pe.isv.theta, pte.isv.theta);
  EXPECT_NEAR(pe.state.Pi0 * rho, 0.0, 1e-12 * std::abs(pe.state.solid.p) + 1e-13);
  EXPECT_NEAR(pe.state.e, e, 1e-12 * e);
}

TEST(Pe, IncludesTheSolidStrainEnergyTerm) {
  // With a solid strain, Pi0 = (p2 - p1 - s2 : rho2 e2) / rho vanishes, so p1 != p2.
  const auto k = sand();
  MixtureIsv isv = test::reference_isv();
  isv.lambda = {-2e-3, 1e-3, 0.0, 0.0, 0.0};
  for (int i = 0; i < 5; ++i) isv.e[i] = -(1 - isv.theta) * isv.lambda[i];
  const EquilibriumPoint pe = pe_state(k, 1.0, 1.0, isv);
  ASSERT_EQ(pe.status, EosStatus::kOk);
  const MixturePoint& m = pe.state;
  const double work = 2.0 * m.G2 * m.phases.rho2 * m.phases.rho2 * m.phases.q2;
  EXPECT_GT(work, 1e-6);
  EXPECT_NEAR(m.solid.p - m.gas.p, work, 1e-12 * std::abs(m.solid.p) + 1e-13);
}

TEST(Equilibrium, BadInputIsReported) {
  const auto k = sand();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pte_state(k, nan, 0.0, kC0).status, EosStatus::kBadInput);
  EXPECT_EQ(pte_state(k, -1.0, 0.0, kC0).status, EosStatus::kBadInput);
  EXPECT_EQ(pte_state(k, 0.4, 0.0, 0.0).status, EosStatus::kFractionOutOfRange);
  EXPECT_EQ(pte_state(k, 0.4, -5.0, kC0).status, EosStatus::kNoEquilibrium);
  MixtureIsv isv = test::reference_isv();
  EXPECT_EQ(pe_state(k, 0.4, nan, isv).status, EosStatus::kBadInput);
  EXPECT_EQ(pe_state(k, 0.4, -5.0, isv).status, EosStatus::kNoEquilibrium);
}

}  // namespace
}  // namespace ver::eos
