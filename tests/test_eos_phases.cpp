// Phase potentials (eq. 11, 13, 14): reference states, finite-difference derivatives.
#include <gtest/gtest.h>

#include <cmath>

#include "eos_module/phases.hpp"
#include "sand_constants.hpp"

namespace ver::eos {
namespace {

using test::sand;

TEST(GasEos, ReferenceState) {
  const auto g = sand().gas;
  const Potential f = gas_potential(g, g.rho0, 0.0);
  const Thermo t = thermo_from(f, g.rho0);
  EXPECT_NEAR(t.p / test::kP0, 1.0, 1e-14);
  EXPECT_NEAR(t.T / test::kT0, 1.0, 1e-15);
  EXPECT_EQ(f.e, 0.0);
  EXPECT_NEAR(g.rho0, 0.00121107266, 1e-11);
}

TEST(GasEos, IsTheIdealGas) {
  const auto g = sand().gas;
  for (double rho : {1e-5, 1e-3, 0.1, 2.0}) {
    for (double T : {10.0, 293.0, 1e4, 1e7}) {
      const double S = gas_entropy(g, rho, T);
      const Thermo t = thermo_from(gas_potential(g, rho, S), rho);
      EXPECT_NEAR(t.T / T, 1.0, 1e-13);
      EXPECT_NEAR(t.p / ((g.gamma - 1.0) * rho * g.cv * T), 1.0, 1e-13);
      EXPECT_NEAR(gas_potential(g, rho, S).e, g.cv * (T - g.T0), 1e-13 * g.cv * (T + g.T0));
      EXPECT_NEAR(t.cs2 / (g.gamma * t.p / rho), 1.0, 1e-12);  // c^2 = g p / rho
      EXPECT_NEAR(t.de_dT_rho / g.cv, 1.0, 1e-13);
      EXPECT_NEAR(t.de_drho_T, 0.0, 1e-12 * g.cv * T / rho);
    }
  }
}

TEST(SolidEos, ReferenceState) {
  const auto s = sand().solid;
  const Potential f = solid_potential(s, s.rho0, 0.0, 0.0);
  const Thermo t = thermo_from(f, s.rho0);
  EXPECT_NEAR(t.p / test::kP0, 1.0, 1e-12);
  EXPECT_NEAR(t.T / test::kT0, 1.0, 1e-15);
  EXPECT_EQ(f.e, 0.0);
  // Isentropic bulk modulus at the reference state is rho0s a0^2 (the EOS is written in a0).
  EXPECT_NEAR(s.rho0 * t.cs2 / (s.rho0 * s.a0 * s.a0), 1.0, 1e-12);
}

TEST(SolidEos, ShearStressIsTheStrainDerivative) {
  // s2_ij = de2/de2_ij = 2 G2 rho2 e2_ij (eq. 13): d e / d q = s2 : e2 / (2 q) = G2 rho2.
  const auto s = sand().solid;
  for (double delta : {0.7, 1.0, 2.0}) {
    const double rho = delta * s.rho0;
    const double q = 1e-6, h = 1e-9;
    const double de_dq =
        (solid_potential(s, rho, 0.0, q + h).e - solid_potential(s, rho, 0.0, q - h).e) / (2 * h);
    EXPECT_NEAR(de_dq / (solid_shear_modulus(s, rho) * rho), 1.0, 1e-7);
  }
}

/// Central differences of e, e_r, e_S against the analytic jet.
void expect_jet_matches_differences(const auto& potential, double rho, double S, double cv) {
  const Potential f = potential(rho, S);
  const double hr = 1e-5 * rho, hS = 1e-5 * cv;
  const Potential rp = potential(rho + hr, S), rm = potential(rho - hr, S);
  const Potential sp = potential(rho, S + hS), sm = potential(rho, S - hS);
  auto rel = [](double fd, double exact, double scale) {
    return std::abs(fd - exact) / (std::abs(exact) + scale);
  };
  const double er_scale = std::abs(f.e_S) * cv / rho;
  EXPECT_LT(rel((rp.e - rm.e) / (2 * hr), f.e_r, er_scale), 1e-8) << rho << " " << S;
  EXPECT_LT(rel((sp.e - sm.e) / (2 * hS), f.e_S, 0.0), 1e-8) << rho << " " << S;
  EXPECT_LT(rel((rp.e_r - rm.e_r) / (2 * hr), f.e_rr, er_scale / rho), 1e-7) << rho << " " << S;
  EXPECT_LT(rel((sp.e_r - sm.e_r) / (2 * hS), f.e_rS, 0.0), 1e-7) << rho << " " << S;
  EXPECT_LT(rel((rp.e_S - rm.e_S) / (2 * hr), f.e_rS, 0.0), 1e-7) << rho << " " << S;
  EXPECT_LT(rel((sp.e_S - sm.e_S) / (2 * hS), f.e_SS, 0.0), 1e-7) << rho << " " << S;
}

TEST(SolidEos, DerivativesMatchFiniteDifferences) {
  const auto s = sand().solid;
  for (double delta : {0.5, 0.8, 1.0, 1.5, 2.0, 3.0}) {
    for (double T : {50.0, 293.0, 3000.0, 1e5}) {
      for (double q : {0.0, 1e-6}) {
        const double rho = delta * s.rho0;
        const double S = solid_entropy(s, rho, T);
        expect_jet_matches_differences(
            [&](double r, double x) { return solid_potential(s, r, x, q); }, rho, S, s.cv);
      }
    }
  }
}

TEST(GasEos, DerivativesMatchFiniteDifferences) {
  const auto g = sand().gas;
  for (double delta : {0.5, 1.0, 3.0, 100.0, 1000.0}) {
    for (double T : {50.0, 293.0, 1e4, 1e7}) {
      const double rho = delta * g.rho0;
      expect_jet_matches_differences([&](double r, double x) { return gas_potential(g, r, x); },
                                     rho, gas_entropy(g, rho, T), g.cv);
    }
  }
}

TEST(SolidEos, TensionGivesNegativePressure) {
  const auto s = sand().solid;
  const double rho = 0.9 * s.rho0;
  const Thermo t = thermo_from(solid_potential(s, rho, solid_entropy(s, rho, s.T0), 0.0), rho);
  EXPECT_LT(t.p, -1.0);  // about -4 GPa at 10 % expansion
  EXPECT_GT(t.cs2, 0.0);
}

}  // namespace
}  // namespace ver::eos
