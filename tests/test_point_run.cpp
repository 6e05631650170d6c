// The material-point driver along every path kind: energy balance from the written columns,
// entropy production, the path conditions (lateral stress, pressure) and the compaction physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "driver_stub/point/csv.hpp"
#include "driver_stub/point/energy_balance.hpp"
#include "test_point_support.hpp"

namespace {

using point_test::balance;
using point_test::Csv;
using point_test::run_text;

constexpr double kEnergyTolerance = 1e-8;  // |delta e - int sigma:D/rho dt| / gross work

/// The checks every path must pass: it ran, finite values, 0 < theta < 1, energy, entropy.
void expect_sound(const point_test::Run& run) {
  ASSERT_TRUE(run.result.ok) << run.result.error;
  const Csv& c = run.csv;
  ASSERT_GT(c.size(), 10u);
  for (const auto& row : c.rows)
    for (std::size_t j = 0; j < row.size(); ++j)
      ASSERT_TRUE(std::isfinite(row[j])) << c.names[j] << " at step " << row[0];
  for (const double theta : c.column("theta")) {
    ASSERT_GT(theta, 0.0);
    ASSERT_LT(theta, 1.0);
  }
  const point_test::Balance b = balance(c);
  EXPECT_GT(b.gross, 0.0);
  EXPECT_LE(b.relative(), kEnergyTolerance)
      << "delta e " << b.delta_e << " work " << b.work << " gross " << b.gross;
  point_test::expect_entropy_production_nonnegative(c);
}

TEST(PointRun, UniaxialStrainLoadUnloadHoldReloadIntoTension) {
  const point_test::Run run = run_text(
      "uniaxial_strain rate = 1e5 density = 1.2\n"
      "uniaxial_strain rate = 1e5 density = 1.15\n"   // unloading
      "uniaxial_strain rate = 0 duration = 1e-6\n"    // hold: the stress relaxes
      "uniaxial_strain rate = 1e5 density = 1.3\n"    // reloading
      "uniaxial_strain rate = 1e5 density = 1.1\n");  // unloading into tension
  expect_sound(run);
  const Csv& c = run.csv;
  EXPECT_NEAR(c.rows.back()[c.index("rho_g_cm3")], 1.1, 1e-12);
  const std::vector<double> p = c.column("p_GPa");
  EXPECT_LT(*std::min_element(p.begin(), p.end()), 0.0) << "the unloading never reached tension";
  for (std::size_t k = 0; k < c.size(); ++k) {  // uniaxial strain: no lateral motion
    EXPECT_EQ(c.at(k, "D22_1_s"), 0.0);
    EXPECT_EQ(c.at(k, "D33_1_s"), 0.0);
  }
}

TEST(PointRun, UniaxialStressHasNoLateralStress) {
  const point_test::Run run = run_text(
      "uniaxial_stress rate = 1e3 strain = -0.02\n"
      "uniaxial_stress rate = 1e3 strain = -0.015\n");
  expect_sound(run);
  const Csv& c = run.csv;
  double peak = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k)
    peak = std::max(peak, std::abs(c.at(k, "sigma11_GPa")));
  for (std::size_t k = 1; k < c.size(); ++k) {
    const double scale =
        std::max({std::abs(c.at(k - 1, "sigma11_GPa")), std::abs(c.at(k - 1, "p_GPa")), 1e-4});
    ASSERT_LE(std::abs(c.at(k, "sigma22_GPa")), 1e-9 * scale) << "step " << k;
    ASSERT_LE(std::abs(c.at(k, "sigma33_GPa")), 1e-9 * scale) << "step " << k;
  }
  EXPECT_GT(peak, 1e-4);
  EXPECT_NEAR(c.rows.back()[c.index("eps11")], -0.015, 1e-12);
}

TEST(PointRun, HydrostaticCompressionAndRelease) {
  const point_test::Run run = run_text(
      "hydrostatic rate = 1e4 density = 1.0\n"
      "hydrostatic rate = 1e4 density = 0.9\n");
  expect_sound(run);
  const Csv& c = run.csv;
  const std::vector<double> p = c.column("p_GPa");
  const double peak =
      std::max(*std::max_element(p.begin(), p.end()), -*std::min_element(p.begin(), p.end()));
  for (std::size_t k = 0; k < c.size(); ++k) {  // isotropic: no deviator beyond round-off
    EXPECT_NEAR(c.at(k, "sigma11_GPa"), -p[k], 1e-11 * peak);
    EXPECT_NEAR(c.at(k, "sigma22_GPa"), -p[k], 1e-11 * peak);
    EXPECT_NEAR(c.at(k, "sigma33_GPa"), -p[k], 1e-11 * peak);
  }
  EXPECT_NEAR(c.rows.back()[c.index("rho_g_cm3")], 0.9, 1e-12);
}

/// Constant pressure p: theta at the end and whether it fell all the time after the ramp.
struct Compaction {
  double theta_end = 0.0;
  double theta_mid = 0.0;
  bool monotone = true;
};

Compaction constant_pressure(double p, const std::string& duration) {
  const point_test::Run run = run_text("constant_pressure pressure = " + std::to_string(p) +
                                       " ramp = 1e-6 duration = " + duration + "\n");
  expect_sound(run);
  const Csv& c = run.csv;
  Compaction out;
  const std::size_t theta = c.index("theta"), t = c.index("t_s"), pc = c.index("p_GPa");
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (c.rows[k][t] > 1e-6) {
      EXPECT_NEAR(c.rows[k][pc], p, 1e-9 * p) << "pressure off target at step " << k;
    }
    if (c.rows[k][theta] > c.rows[k - 1][theta] + 1e-12) out.monotone = false;
  }
  out.theta_end = c.rows.back()[theta];
  out.theta_mid = c.rows[c.size() / 2][theta];
  return out;
}

TEST(PointRun, ConstantPressureBelowPcRelaxesToTheta00) {
  const ver::Material& m = point_test::material();
  const double theta00 = m.input[ver::Key::TET00];
  const double pc = m.input[ver::Key::PCR];
  const Compaction r = constant_pressure(0.4 * pc, "1e-4");
  EXPECT_TRUE(r.monotone);
  EXPECT_NEAR(r.theta_end, theta00, 1e-6) << "theta did not relax to theta00 = " << theta00;
  EXPECT_GE(r.theta_end, theta00 - 1e-9) << "theta went below theta00 below pc";
}

TEST(PointRun, ConstantPressureAbovePcKeepsCompacting) {
  const ver::Material& m = point_test::material();
  const double theta00 = m.input[ver::Key::TET00];
  const double pc = m.input[ver::Key::PCR];
  const double p = 2.4 * pc;
  const Compaction r = constant_pressure(p, "1e-4");
  EXPECT_TRUE(r.monotone);
  EXPECT_LT(r.theta_end, 0.5 * theta00) << "theta stopped near theta00 above pc";
  // theta0(p) = theta00 (pc/p)^nc is the floor of the closure
  const double floor = theta00 * std::pow(pc / p, m.input[ver::Key::ANCR]);
  EXPECT_GT(r.theta_end, floor * (1.0 - 1e-6));
  EXPECT_LT(r.theta_end, r.theta_mid + 1e-15);
}

TEST(PointRun, SandUniaxialStrainToTwoAtThreeRates) {
  for (const char* rate : {"1e3", "1e5", "1e7"}) {
    SCOPED_TRACE(rate);
    const point_test::Run run =
        run_text(std::string("uniaxial_strain rate = ") + rate + " density = 2.0\n");
    expect_sound(run);
    const Csv& c = run.csv;
    EXPECT_NEAR(c.rows.back()[c.index("rho_g_cm3")], 2.0, 1e-12);
    const std::vector<double> s11 = c.column("sigma11_GPa");
    for (std::size_t k = 1; k < s11.size(); ++k) ASSERT_LT(s11[k], 0.0) << "step " << k;
  }
}

TEST(PointRun, NearlyElasticReleaseNeverLowersTheEntropy) {
  // The state of the sand next to a copper flyer in the host's nearly elastic run (tau0 x 1e9,
  // docs/robustness.md): a shock-like load to 0.4877 g/cm3, a hold, and the release to 0.32 g/cm3
  // at the host's step of 15 ns. The release is reversible but for compaction and heat exchange,
  // so the entropy the EOS recovers from the energy must not fall in any step. (With the
  // compaction force evaluated at the strain of n and the density of n+1 it fell by 1.5e-3 cv.)
  ver::Material m = point_test::material();
  m.dc.compression.tau0 *= 1e9;
  m.dc.tension.tau0 *= 1e9;
  const double cvs = m.eos.solid.cv;
  for (const char* heat : {"kinetic", "adiabatic"}) {
    SCOPED_TRACE(heat);
    const point_test::Run run = run_text(m, std::string("dt = 1.5e-8\nheat = ") + heat +
                                                "\n"
                                                "uniaxial_strain rate = 1e6 density = 0.4877\n"
                                                "uniaxial_strain rate = 0 duration = 6e-6\n"
                                                "uniaxial_strain rate = 1.7e5 density = 0.32\n");
    expect_sound(run);
    const Csv& c = run.csv;
    const std::vector<double> S = c.column("S_kJ_gK"), s11 = c.column("sigma11_GPa");
    EXPECT_GT(*std::max_element(s11.begin(), s11.end()), 0.5) << "the release ends in tension";
    double worst = 0.0;
    for (std::size_t k = 1; k < S.size(); ++k) worst = std::min(worst, S[k] - S[k - 1]);
    EXPECT_GE(worst, -1e-12 * cvs) << "largest fall of S in one step: " << worst / cvs << " cv";
  }
}

TEST(PointRun, SummaryBalanceAgreesWithTheColumns) {
  // the driver's own balance (EnergyBalance fed through balance_row) against the CSV read back
  ver::point::PathFileResult parsed =
      ver::point::parse_path_file("uniaxial_strain rate = 1e6 density = 1.0\n", "s.path");
  ASSERT_TRUE(parsed.path.has_value());
  std::ostringstream out;
  ver::point::CsvWriter writer(out);
  ver::point::EnergyBalance own;
  const ver::point::RunResult r =
      ver::point::run_path(point_test::material(), *parsed.path, [&](const ver::point::Row& row) {
        writer(row);
        own.add(ver::point::balance_row(row));
      });
  ASSERT_TRUE(r.ok) << r.error;
  const point_test::Balance b = balance(point_test::parse_csv(out.str()));
  EXPECT_DOUBLE_EQ(own.delta_e(), b.delta_e);
  EXPECT_NEAR(own.work(), b.work, 1e-14 * b.gross);
  EXPECT_LE(own.relative_error(), kEnergyTolerance);
  EXPECT_EQ(own.rows(), r.stats.steps + 1);
}

TEST(PointRun, EnergyBalanceDetectsMissingWork) {
  // the balance is a real check: drop one step's work and it fails
  const point_test::Run run = run_text("uniaxial_strain rate = 1e5 density = 0.8\n");
  ASSERT_TRUE(run.result.ok);
  Csv c = run.csv;
  const std::size_t mid = c.size() / 2;
  c.rows[mid][c.index("dt_s")] *= 0.5;
  EXPECT_GT(balance(c).relative(), kEnergyTolerance);
}

}  // namespace
