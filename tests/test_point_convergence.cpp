// Convergence in dt of the material point: sigma11 at a fixed axial strain with fixed steps dt,
// against a run with 16 times smaller steps, for dt halving. The kernel integrates theta, chi and
// the stress return by backward Euler, so the expected order is 1.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "test_point_support.hpp"

namespace {

/// sigma11 at the end of uniaxial strain at `rate` (1/s) to log strain `strain` in `n` fixed steps.
double sigma11_at(double rate, double strain, int n) {
  const double dt = std::abs(strain) / rate / n;
  const point_test::Run run = point_test::run_text(
      fmt::format("dt = {:.17g}\nuniaxial_strain rate = {} strain = {}\n", dt, rate, strain));
  EXPECT_TRUE(run.result.ok) << run.result.error;
  EXPECT_EQ(run.result.stats.steps, n);
  const point_test::Csv& c = run.csv;
  EXPECT_NEAR(c.rows.back()[c.index("eps11")], strain, 1e-13);
  return c.rows.back()[c.index("sigma11_GPa")];
}

/// Observed orders log2(err(dt) / err(dt/2)) for n = n0, 2 n0, ...; err(dt) = |s(dt) - s(dt/16)|.
std::vector<double> observed_orders(double rate, double strain, int n0, int levels) {
  std::vector<double> errors;
  for (int k = 0; k < levels; ++k) {
    const int n = n0 << k;
    errors.push_back(std::abs(sigma11_at(rate, strain, n) - sigma11_at(rate, strain, 16 * n)));
  }
  std::vector<double> orders;
  std::string report = fmt::format("rate {:g} 1/s, strain {}: ", rate, strain);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    report += fmt::format("n={} err={:.3e}", n0 << k, errors[k]);
    if (k > 0) {
      EXPECT_LT(errors[k], errors[k - 1]) << "the error did not fall when dt halved";
      orders.push_back(std::log2(errors[k - 1] / errors[k]));
      report += fmt::format(" order={:.3f}", orders.back());
    }
    report += k + 1 < errors.size() ? "; " : "";
  }
  std::cout << report << '\n';
  ::testing::Test::RecordProperty(fmt::format("orders_rate_{:g}", rate), report);
  return orders;
}

TEST(PointConvergence, FirstOrderInDtAt1e5) {
  const std::vector<double> orders = observed_orders(1e5, -0.3, 50, 4);
  ASSERT_EQ(orders.size(), 3u);
  EXPECT_NEAR(orders.back(), 1.0, 0.15);
}

TEST(PointConvergence, FirstOrderInDtAt1e7) {
  const std::vector<double> orders = observed_orders(1e7, -0.05, 50, 4);
  ASSERT_EQ(orders.size(), 3u);
  EXPECT_NEAR(orders.back(), 1.0, 0.15);
}

}  // namespace

namespace {

/// sigma11 (GPa) at the end of uniaxial strain at `rate` (1/s) from 0.4 to 2.0 g/cm3, with the
/// path settings `settings` (one `key = value` per line).
double sigma11_to_density_2(double rate, const std::string& settings,
                            ver::point::RunStats* stats = nullptr) {
  const point_test::Run run = point_test::run_text(
      fmt::format("{}uniaxial_strain rate = {} density = 2.0\n", settings, rate));
  EXPECT_TRUE(run.result.ok) << run.result.error;
  if (stats) *stats = run.result.stats;
  const point_test::Csv& c = run.csv;
  return c.rows.back()[c.index("sigma11_GPa")];
}

/// The default run (global tolerance 1e-3) against a reference from fixed steps: Richardson
/// between 8000 and 16000 steps (first order: s = 2 s_16000 - s_8000), itself checked against
/// 4000 / 8000. Without the global control the 1e7 1/s run is 0.7 % off (the finding),
/// so the comparison can fail.
void expect_default_within_global_tolerance(double rate) {
  const double length = std::log(2.0 / 0.4) / rate;  // s
  const auto fixed = [&](int n) {
    return sigma11_to_density_2(rate, fmt::format("dt = {:.17g}\n", length / n));
  };
  const double s4 = fixed(4000), s8 = fixed(8000), s16 = fixed(16000);
  const double reference = 2.0 * s16 - s8;
  ASSERT_LT(std::abs(reference - (2.0 * s8 - s4)), 3e-4 * std::abs(reference))
      << "the fixed-step reference is not converged";
  ver::point::RunStats stats;
  const double s = sigma11_to_density_2(rate, "", &stats);
  const double error = std::abs(s - reference) / std::abs(reference);
  std::cout << fmt::format(
      "rate {:g} 1/s: default sigma11 {:.9g} GPa, reference {:.9g} GPa, "
      "relative difference {:.3g}, estimate {:.3g}, local tolerance {:.3g}, "
      "{} pilot pass(es)\n",
      rate, s, reference, error, stats.global.estimate, stats.global.local_tolerance,
      stats.global.passes);
  EXPECT_LT(error, 1e-3);
  EXPECT_TRUE(stats.global.met);
  EXPECT_LE(stats.global.estimate, 1e-3);
  EXPECT_GE(stats.global.passes, 1);
}

TEST(PointGlobalError, DefaultWithin1e3OfAConvergedRunAt1e3) {
  expect_default_within_global_tolerance(1e3);
}
TEST(PointGlobalError, DefaultWithin1e3OfAConvergedRunAt1e5) {
  expect_default_within_global_tolerance(1e5);
}
TEST(PointGlobalError, DefaultWithin1e3OfAConvergedRunAt1e7) {
  expect_default_within_global_tolerance(1e7);
}

/// The control is what makes the difference: switched off, the 1e7 1/s run keeps the local
/// tolerance 1e-4 and its error is several times the global tolerance; its estimate says so.
TEST(PointGlobalError, SwitchedOffTheLocalToleranceAloneIsNotEnoughAt1e7) {
  const double rate = 1e7;
  ver::point::RunStats off, on;
  const double s_off = sigma11_to_density_2(rate, "global_tolerance = 0\n", &off);
  const double s_on = sigma11_to_density_2(rate, "", &on);
  EXPECT_EQ(off.global.passes, 0);
  EXPECT_GT(on.global.passes, 1);  // the pilot found the first local tolerance too loose
  EXPECT_LT(on.global.local_tolerance, 1e-4);
  EXPECT_GT(std::abs(s_off - s_on) / std::abs(s_on), 2e-3);
}

}  // namespace
