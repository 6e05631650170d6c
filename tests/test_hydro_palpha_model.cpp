// The P-alpha comparator cell by cell (driver_stub/hydro/materials/p_alpha*.cpp, docs/palpha.md):
// its solid against the library's eq. 11 potential, the crush curve and the elastic path, the
// implicit alpha-p solve (crush curve, full compaction above Ps, elastic unloading along the
// path, failures reported), the strength scaling, and the directly constructed Hugoniot.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "driver_stub/hydro/materials/p_alpha_hugoniot.hpp"
#include "driver_stub/hydro/materials/p_alpha_input.hpp"
#include "driver_stub/hydro/materials/p_alpha_root.hpp"
#include "eos_module/phases.hpp"
#include "eos_module/potential.hpp"

namespace {

using namespace ver::hydro;

const std::string kVpFile = VER_DATA_DIR "/VP_data";
constexpr double kGPa = 1e10;

PAlphaMaterial sand(double pe = 1e7, double ps = 1.25e10, double n = 2.0, double ce = 2e5) {
  PAlphaParams k;
  k.pe = pe;
  k.ps = ps;
  k.n = n;
  k.ce = ce;
  const VonMisesParams vm;
  return make_p_alpha("test.in", 7, "sand", k, &vm, kVpFile);
}

TEST(HydroPAlphaModel, BracketedNewtonToleranceCapAndSafeguard) {
  int calls = 0;
  const auto cube = [&](double x, double& f, double& df) {
    ++calls;
    f = x * x * x - 2.0;
    df = 3.0 * x * x;
  };
  const RootResult r = bracketed_newton(cube, 0.0, 5.0, 5.0, 1e-13, 50);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::cbrt(2.0), 1e-13);
  EXPECT_LT(r.iterations, 12);  // monotone Newton from the upper end
  EXPECT_FALSE(bracketed_newton(cube, 0.0, 5.0, 5.0, 1e-13, 2).converged);  // the cap
  // a zero derivative at the root and a Newton step out of the bracket: bisection takes over
  const auto flat = [](double x, double& f, double& df) {
    f = (x - 1.0) * (x - 1.0) * (x - 1.0);
    df = x < 1.2 ? 0.0 : 3.0 * (x - 1.0) * (x - 1.0);
  };
  const RootResult b = bracketed_newton(flat, 0.0, 3.0, 0.1, 1e-12, 200);
  EXPECT_TRUE(b.converged);
  EXPECT_NEAR(b.x, 1.0, 1e-4);  // |f| < 1e-12 there
}

TEST(HydroPAlphaModel, SolidIsTheLibrarysEquation11InHostUnits) {
  const PAlphaMaterial m = sand();
  const PAlphaSolid& s = m.model.solid();
  // the SAND row: rho0s = 2.65, a0 = 4.057 km/s, gamma0 = 0.55, cvs = 0.75 J/(g K), p0 = 1 bar
  EXPECT_DOUBLE_EQ(s.rho0(), 2.65);
  const SolidPoint ref = s.at(2.65, 0.0);
  EXPECT_NEAR(ref.p, 1e6, 1e-6);                  // p0 = 1 bar = 1e6 dyn/cm2
  EXPECT_NEAR(ref.T * 11604.51812, 293.0, 1e-9);  // T0
  EXPECT_NEAR(std::sqrt(ref.cs2), 4.057e5, 1e-3 * 4.057e5);
  // against the potential in model units at a hot compressed state: rho2 = 3.1, S = 2e-3
  ver::eos::SolidConstants k;
  k.rho0 = 2.65, k.a0 = 4.057, k.b0 = 3.43, k.alpha = 0.1, k.beta = 1.0, k.gamma = 0.55;
  k.cv = 7.5e-4, k.T0 = 293.0, k.p0 = 1e-4;
  const double rho = 3.1, S = 2e-3;
  const auto t = ver::eos::thermo_from(ver::eos::solid_potential(k, rho, S, 0.0), rho);
  const double e = ver::eos::solid_potential(k, rho, S, 0.0).e * 1e10;  // (km/s)^2 -> erg/g
  const SolidPoint h = s.at(rho, e);
  EXPECT_NEAR(h.p, t.p * kGPa, 1e-10 * t.p * kGPa);
  EXPECT_NEAR(h.T * 11604.51812, t.T, 1e-9 * t.T);
  EXPECT_NEAR(h.cs2, t.cs2 * 1e10, 1e-9 * t.cs2 * 1e10);
  // (dp/drho)_e by central differences
  const double d = 1e-6 * rho;
  EXPECT_NEAR(h.dpdr, (s.at(rho + d, e).p - s.at(rho - d, e).p) / (2 * d), 1e-6 * h.dpdr);
  EXPECT_NEAR(h.dpde, (s.at(rho, e * 1.001).p - s.at(rho, e * 0.999).p) / (0.002 * e),
              1e-8 * h.dpde);
}

TEST(HydroPAlphaModel, CrushCurveAndElasticPath) {
  const PAlphaMaterial m = sand();
  const PAlpha& pa = m.model;
  EXPECT_DOUBLE_EQ(pa.alpha0(), 2.65 / 0.4);
  EXPECT_DOUBLE_EQ(pa.crush_alpha(1e7), pa.alpha_e());
  EXPECT_DOUBLE_EQ(pa.crush_alpha(1.25e10), 1.0);
  EXPECT_DOUBLE_EQ(pa.crush_alpha(5e10), 1.0);
  const double p = 0.4 * kGPa, x = (1.25e10 - p) / (1.25e10 - 1e7);
  EXPECT_NEAR(pa.crush_alpha(p), 1.0 + (pa.alpha_e() - 1.0) * x * x, 1e-14);
  const double dp = 1e3;
  EXPECT_NEAR(pa.crush_slope(p), (pa.crush_alpha(p + dp) - pa.crush_alpha(p - dp)) / (2 * dp),
              1e-6 * std::abs(pa.crush_slope(p)));
  // the elastic path: no compaction of the solid (h = 1), the porous sound speed ce at alpha0
  EXPECT_EQ(pa.elastic_slope(1.0), 0.0);
  const double c0 = std::sqrt(pa.solid().at(2.65, 0.0).cs2), k0 = 2.65 * c0 * c0;
  const double h0 = 2e5 / c0;
  EXPECT_NEAR(pa.elastic_slope(pa.alpha0()),
              pa.alpha0() * pa.alpha0() / k0 * (1.0 - 1.0 / (h0 * h0)), 1e-12);
  // alpha_e by an independent quadrature: p(alpha) = p_init + int dalpha / A(alpha) (Simpson)
  const auto p_of = [&](double a) {
    const int n = 2000;
    const double h = (a - pa.alpha0()) / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double w = i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w / pa.elastic_slope(pa.alpha0() + i * h);
    }
    return pa.initial_pressure() + sum * h / 3.0;
  };
  EXPECT_NEAR(p_of(pa.alpha_e()), 1e7, 1e-6 * 1e7);
  EXPECT_LT(pa.alpha_e(), pa.alpha0());
}

/// A homogeneous cell compressed or released in steps, energy by the trapezoidal work.
struct Path {
  const PAlpha& pa;
  double rho, e, alpha, p;
  PAlphaCell last;
  void to(double rho_new, int steps) {
    const double r0 = rho;
    for (int i = 1; i <= steps; ++i) {
      const double r = r0 + (rho_new - r0) * i / steps;
      const double dv = 1.0 / r - 1.0 / rho;
      // e_new = e - (p + p_new)/2 dv, solved by fixed point (two passes suffice at small dv)
      double e_new = e - p * dv;
      for (int it = 0; it < 20; ++it) {
        const PAlphaCell c = pa.cell(r, e_new, alpha, p, ElasticRule::kPath);
        ASSERT_EQ(c.status, PAlphaStatus::kOk) << describe(c);
        e_new = e - 0.5 * (p + c.p) * dv;
        last = c;
      }
      rho = r;
      e = e_new;
      alpha = last.alpha;
      p = last.p;
    }
  }
};

TEST(HydroPAlphaModel, LoadingFollowsTheCrushCurveAndCompactsFullyAbovePs) {
  const PAlphaMaterial m = sand();
  const PAlpha& pa = m.model;
  Path path{pa, 0.4, 0.0, pa.alpha0(), pa.initial_pressure(), {}};
  for (const double rho : {0.5, 0.8, 1.2, 1.6, 2.0}) {
    path.to(rho, 400);
    EXPECT_EQ(path.last.branch, PAlphaBranch::kCrush) << rho;
    EXPECT_NEAR(path.alpha, pa.crush_alpha(path.p), 1e-10) << rho;
    EXPECT_NEAR(path.p, pa.pressure(rho, path.e, path.alpha), 1e-9 * path.p);
  }
  path.to(2.9, 400);  // beyond Ps: no porosity left
  EXPECT_GT(path.p, 1.25e10);
  EXPECT_EQ(path.alpha, 1.0);
  // and the state at a given (rho, e) is the same with alpha frozen from there
  const PAlphaCell c = pa.cell(path.rho, path.e, 1.0, 0.0, ElasticRule::kFrozen);
  EXPECT_EQ(c.alpha, 1.0);
  EXPECT_NEAR(c.p, path.p, 1e-12 * path.p);
}

TEST(HydroPAlphaModel, UnloadingFollowsTheElasticPath) {
  const PAlphaMaterial m = sand();
  const PAlpha& pa = m.model;
  Path path{pa, 0.4, 0.0, pa.alpha0(), pa.initial_pressure(), {}};
  path.to(1.5, 2000);
  const double a_peak = path.alpha, p_peak = path.p;
  ASSERT_GT(p_peak, 0.3 * kGPa);
  ASSERT_LT(p_peak, 1.25e10);
  // release until the pressure is nearly gone
  double rho = path.rho;
  while (path.p > 0.02 * p_peak) {
    rho *= 0.9995;
    path.to(rho, 1);
    EXPECT_NE(path.last.branch, PAlphaBranch::kCrush);
  }
  // the exact elastic path from (p_peak, a_peak) to the final pressure, RK4 in p
  const int n = 20000;
  const double h = (path.p - p_peak) / n;
  double a = a_peak;
  for (int i = 0; i < n; ++i) {
    const double k1 = pa.elastic_slope(a), k2 = pa.elastic_slope(a + 0.5 * h * k1);
    const double k3 = pa.elastic_slope(a + 0.5 * h * k2), k4 = pa.elastic_slope(a + h * k3);
    a += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_GT(path.alpha, a_peak);  // the pores reopen elastically...
  EXPECT_NEAR(path.alpha - a_peak, a - a_peak, 0.01 * (a - a_peak));  // ...along the path
  EXPECT_LT(path.alpha, 0.5 * (a_peak + pa.alpha0()));                // and not to alpha0
  // reloading retraces the path and rejoins the crush curve at p_peak
  path.to(1.5, 2000);
  EXPECT_NEAR(path.alpha, a_peak, 2e-3 * a_peak);
  path.to(1.8, 400);
  EXPECT_EQ(path.last.branch, PAlphaBranch::kCrush);
  EXPECT_NEAR(path.alpha, pa.crush_alpha(path.p), 1e-10);
}

TEST(HydroPAlphaModel, FullyCompactedStaysCompacted) {
  const PAlphaMaterial m = sand();
  const PAlpha& pa = m.model;
  Path path{pa, 0.4, 0.0, pa.alpha0(), pa.initial_pressure(), {}};
  path.to(2.9, 4000);
  ASSERT_EQ(path.alpha, 1.0);
  path.to(2.4, 2000);
  EXPECT_EQ(path.alpha, 1.0);  // h(1) = 1: no elastic porosity once the pores are gone
}

TEST(HydroPAlphaModel, FailuresAreReported) {
  const PAlphaMaterial m = sand();
  const PAlpha& pa = m.model;
  const PAlphaCell nan = pa.cell(1.0, std::nan(""), 3.0, 0.0, ElasticRule::kPath);
  EXPECT_EQ(nan.status, PAlphaStatus::kBadInput);
  const PAlphaCell cold = pa.cell(2.65, -1e12, 1.0, 0.0, ElasticRule::kFrozen);
  EXPECT_EQ(cold.status, PAlphaStatus::kNonPositiveTemperature);
  EXPECT_NE(describe(cold).find("temperature"), std::string::npos);
  // a block stops at the failed cell and says which
  const double rho[3] = {0.4, 0.4, 2.65}, e[3] = {0.0, 0.0, -1e12}, p_old[3] = {0, 0, 0};
  double phi[3] = {1 / pa.alpha0(), 1 / pa.alpha0(), 1.0};
  double p[3], T[3], cs[3], dpde[3];
  PAlphaCell failed;
  EXPECT_EQ(
      pa.eos_block(3, rho, e, p_old, phi, 1, ElasticRule::kFrozen, true, p, T, cs, dpde, &failed),
      2);
  EXPECT_EQ(failed.status, PAlphaStatus::kNonPositiveTemperature);
}

TEST(HydroPAlphaModel, StrengthScalesWithTheSolidFraction) {
  const PAlphaMaterial m = sand();
  const PAlphaStrength& s = m.strength;
  EXPECT_NEAR(s.g0(), 2.65 * 3.43e5 * 3.43e5, 1e-6 * s.g0());  // rho0s b0^2
  EXPECT_DOUBLE_EQ(s.y0(), 0.2 * kGPa);                        // Y1C
  const double phi = 0.25, dt = 1e-8;
  double sdev[6] = {0, 0, 0, 0, 0, 0}, shear = 0.0;
  const double d[6] = {-1e3, 0, 0, 0, 0, 0};  // uniaxial compression rate
  s.update_block(1, dt, &phi, 1, d, sdev, &shear);
  EXPECT_DOUBLE_EQ(shear, s.g0() * phi);
  EXPECT_NEAR(sdev[0], 2.0 * shear * dt * (-1e3 * 2.0 / 3.0), 1e-9 * std::abs(sdev[0]));
  for (int i = 0; i < 2000; ++i) s.update_block(1, dt, &phi, 1, d, sdev, &shear);
  const double eq = std::sqrt(1.5 * (sdev[0] * sdev[0] + sdev[1] * sdev[1] + sdev[2] * sdev[2]));
  EXPECT_NEAR(eq, s.y0() * phi, 1e-9 * s.y0());
}

TEST(HydroPAlphaModel, DirectHugoniotSatisfiesTheJumpConditions) {
  const PAlphaMaterial m = sand();
  const PAlpha& pa = m.model;
  const double p00 = pa.initial_pressure();
  double last_up = 0.0;
  for (const double p : {0.05e10, 0.2e10, 0.8e10, 1.25e10, 3e10, 10e10}) {
    const PAlphaHugoniotPoint h = p_alpha_hugoniot_at_pressure(pa, 0.0, p);
    ASSERT_TRUE(h.ok) << p;
    EXPECT_NEAR(h.e, 0.5 * (p + p00) * (1 / 0.4 - 1 / h.rho), 1e-12 * h.e);
    EXPECT_NEAR(pa.pressure(h.rho, h.e, h.alpha), p, 1e-9 * p);
    EXPECT_NEAR(p - p00, 0.4 * h.us * h.up, 1e-9 * p);
    EXPECT_DOUBLE_EQ(h.alpha, pa.crush_alpha(p));
    EXPECT_GT(h.up, last_up);
    last_up = h.up;
    // and the cell solve puts that state on the same branch
    const PAlphaCell c = pa.cell(h.rho, h.e, pa.alpha0(), p00, ElasticRule::kFrozen);
    EXPECT_NEAR(c.alpha, h.alpha, 1e-9);
  }
  const PAlphaHugoniotPoint byu = p_alpha_hugoniot_at_velocity(pa, 0.0, 1e5);
  ASSERT_TRUE(byu.ok);
  EXPECT_NEAR(byu.up, 1e5, 1e-6 * 1e5);
}

}  // namespace
