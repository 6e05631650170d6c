// The library's safeguarded root finders (common/roots.hpp) on functions with known roots: the
// Newton iteration in a bracket from the ends and from inside, with a zero or a misleading slope,
// and Brent's method.
#include <gtest/gtest.h>

#include <cmath>

#include "common/roots.hpp"

namespace {

TEST(Roots, NewtonInBracketFromEitherEndAndFromInside) {
  // g(x) = x^3 - 2, increasing; root 2^(1/3)
  const auto g = [](double x, double& slope) {
    slope = 3.0 * x * x;
    return x * x * x - 2.0;
  };
  const double root = std::cbrt(2.0);
  for (const double x0 : {0.0, 0.5, 1.2, 1.3, 3.0}) {
    const ver::RootResult r = ver::newton_in_bracket(g, 0.0, 3.0, x0, 1e-14, 100);
    EXPECT_TRUE(r.converged) << "x0 " << x0;
    EXPECT_NEAR(r.x, root, 1e-13) << "x0 " << x0;
    EXPECT_LE(r.iterations, 60) << "x0 " << x0;
  }
}

TEST(Roots, NewtonInBracketBisectsWhenTheSlopeMisleads) {
  // a zero slope at the start (x0 = 0) and a slope of the wrong sign: the bracket keeps the
  // iteration inside [-1, 2] and it still converges to the root 1 of g = x^3 - 1
  const auto flat = [](double x, double& slope) {
    slope = 3.0 * x * x;
    return x * x * x - 1.0;
  };
  const ver::RootResult a = ver::newton_in_bracket(flat, -1.0, 2.0, 0.0, 1e-14, 200);
  EXPECT_TRUE(a.converged);
  EXPECT_NEAR(a.x, 1.0, 1e-13);
  const auto wrong = [](double x, double& slope) {
    slope = -1.0;
    return std::tanh(x - 1.0);
  };
  const ver::RootResult b = ver::newton_in_bracket(wrong, -1.0, 2.0, 1.9, 1e-12, 200);
  EXPECT_TRUE(b.converged);
  EXPECT_NEAR(b.x, 1.0, 1e-11);
  // the cap is reported, not hidden
  const ver::RootResult c = ver::newton_in_bracket(wrong, -1.0, 2.0, 1.9, 1e-15, 3);
  EXPECT_FALSE(c.converged);
  EXPECT_EQ(c.iterations, 3);
}

TEST(Roots, BrentFindsTheRootAndRefusesANonBracket) {
  const auto f = [](double x) { return std::cos(x) - x; };
  const ver::RootResult r = ver::brent(f, 0.0, 1.0, f(0.0), f(1.0), 1e-15, 0.0, 100);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 0.7390851332151607, 1e-14);
  const ver::RootResult n = ver::brent(f, 0.0, 0.5, f(0.0), f(0.5), 1e-15, 0.0, 100);
  EXPECT_FALSE(n.converged);
}

}  // namespace
