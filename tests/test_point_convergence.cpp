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
