// Tests of the global and derived constants (ep_module/derived.hpp) against hand values.
// Units: cm, g, 10 us, K; velocity km/s, pressure GPa, specific energy (km/s)^2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "ep_module/derived.hpp"

namespace {

using ver::derive;
using ver::DerivedResult;
using ver::eq17_log_strain_rate;
using ver::fit_relaxation;
using ver::Key;
using ver::RelaxationFit;
using ver::VerInput;
using ver::YieldFitForm;

// The report's sand (report 5.1), model input units.
VerInput sand_input() {
  VerInput in;
  in[Key::RHO] = 0.4;      // g/cm3
  in[Key::C0G] = 0.34;     // km/s
  in[Key::GAMG] = 1.4;     // 1
  in[Key::RHOS] = 2.65;    // g/cm3, polycrystalline quartz
  in[Key::C0S] = 4.057;    // km/s
  in[Key::B0S] = 3.43;     // km/s
  in[Key::ALF] = 0.1;      // 1
  in[Key::BET] = 1.0;      // 1
  in[Key::GAMS] = 0.55;    // 1
  in[Key::CVS] = 7.5e-4;   // (km/s)^2/K
  in[Key::PRS0] = 1e-4;    // GPa
  in[Key::LGEP1] = -2.0;   // log10(1/s)
  in[Key::LGEP2] = 3.0;    // log10(1/s)
  in[Key::Y1C] = 0.2;      // GPa
  in[Key::Y2C] = 0.4;      // GPa
  in[Key::Y1T] = 0.2;      // GPa
  in[Key::Y2T] = 0.4;      // GPa
  in[Key::AN2] = 1e4;      // 1
  in[Key::AM2] = 1e6;      // 1
  in[Key::TET00] = 0.25;   // 1
  in[Key::PCR] = 1.25;     // GPa
  in[Key::ANCR] = 4.0;     // 1
  in[Key::PSI00] = 150.0;  // (10 us)/cm^2 (15 s/m^2)
  in[Key::D0] = 0.01;      // cm
  in[Key::AKG] = 2.5e-12;  // g cm/(10 us)^3/K (0.025 W/(m K))
  in[Key::AKS] = 2e-10;    // g cm/(10 us)^3/K (2 W/(m K))
  in[Key::AHTS] = 400.0;   // 1
  return in;
}

// The 1.57 g/cm3 sand of report 6.1 (fused quartz rho0s = 2.2 g/cm3), yields of Table 1, GPa.
VerInput fused_sand_input(double y1c, double y2c, double y1t, double y2t) {
  VerInput in = sand_input();
  in[Key::RHO] = 1.57;
  in[Key::RHOS] = 2.2;
  in[Key::Y1C] = y1c;
  in[Key::Y2C] = y2c;
  in[Key::Y1T] = y1t;
  in[Key::Y2T] = y2t;
  return in;
}

void expect_rel(double actual, double expected, double rel_tol) {
  EXPECT_NEAR(actual, expected, rel_tol * std::fabs(expected))
      << "actual " << actual << " expected " << expected;
}

// Yield Y at which eq. 17 gives ln(edot): bisection in ln Y (the right-hand side of eq. 17 is
// increasing in Y for D0 > 0: d/dY = 1/Y + sqrt(3/2) D0/Y^2 + m/(1 + m Y) > 0).
double solve_yield(const RelaxationFit& fit, double edot, double G, double N0, double M,
                   YieldFitForm form) {
  const double target = std::log(edot);
  double lo = 1e-8;  // GPa
  double hi = 1e4;   // GPa
  const auto f = [&](double Y) { return eq17_log_strain_rate(fit, Y, G, N0, M, form) - target; };
  EXPECT_LT(f(lo), 0.0);
  EXPECT_GT(f(hi), 0.0);
  for (int i = 0; i < 400 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    const double mid_or_arith = (mid > lo && mid < hi) ? mid : 0.5 * (lo + hi);
    if (f(mid_or_arith) < 0.0) {
      lo = mid_or_arith;
    } else {
      hi = mid_or_arith;
    }
  }
  return 0.5 * (lo + hi);
}

// ---- hand values of the sand (report 5.1) ------------------------------------------------
// rho0g = g p0 / c0^2 = 1.4 * 1e-4 GPa / (0.34 km/s)^2 = 1.4e-4 / 0.1156 = 0.00121107266436 g/cm3
constexpr double kRho0g = 1.4e-4 / 0.1156;
// cvg = c0^2 / (g (g-1) T0) = 0.1156 / (1.4 * 0.4 * 293) = 0.1156 / 164.08
//     = 7.04534373476353e-4 (km/s)^2/K (= 704.5 J/(kg K), air)
constexpr double kCvg = 0.1156 / (1.4 * 0.4 * 293.0);
// theta = (rho0s - rho0)/(rho0s - rho0g) = 2.25 / (2.65 - 0.00121107266436) = 0.849444807315480
constexpr double kTheta = 0.849444807315480;
// c = theta rho0g / rho0 = 0.849444807315480 * 0.00121107266436 / 0.4 = 0.00257184846505552
constexpr double kC = 0.00257184846505552;
// G = rho0s b0^2 = 2.65 * 3.43^2 = 2.65 * 11.7649 = 31.176985 GPa
constexpr double kG = 31.176985;
// K = rho0s a0^2 = 2.65 * 4.057^2 = 2.65 * 16.459249 = 43.61700985 GPa (the report says 37.2)
constexpr double kK = 43.61700985;
// nu = (3K - 2G)/(2 (3K + G)) = (130.85102955 - 62.35397)/(2 * 162.02801455)
//    = 68.49705955 / 324.0560291 = 0.211374124839574
constexpr double kPoisson = 0.211374124839574;

// ---- hand values of the fits ---------------------------------------------------------------
// With q_i = ln(Y_i/2G) + ln(1 + m Y_i) - ln(edot_i), edot1 = 1e-2 1/s = 1e-7 (1/10 us),
// edot2 = 1e3 1/s = 1e-2 (1/10 us), a = sqrt(3/2):
//   D0 = (q1 - q2) Y1 Y2 / (a (Y2 - Y1)),  tau0 = N0 exp(q1 - a D0 / Y1).
// m = M/(2 N0)/(2G) (as printed) or (M/N0) sqrt(2/3)/(2G) (self-consistent). Evaluated with
// 40-digit arithmetic (mpmath) from the values above:
//  sand 0.4 (G = 31.176985):  printed m = 0.801873561539065 1/GPa, sc m = 1.30945404266597 1/GPa
//    Y 0.2/0.4 printed: D0 = 3.4914445264534964 GPa, tau0 = 0.19287168818767036 (10 us)
//    Y 0.2/0.4 sc:      D0 = 3.4721335420792528 GPa, tau0 = 0.23607476179975543 (10 us)
//  sand 1.57 (rho0s 2.2, G = 2.2 * 11.7649 = 25.88278 GPa):
//    Y 0.0375/0.150 printed: D0 = 0.40934681478662567, tau0 = 117.29194241909087
//    Y 0.0375/0.150 sc:      D0 = 0.40709438701998276, tau0 = 129.03904322286991
//    Y 0.010/0.040 printed:  D0 = 0.10993675359717747, tau0 = 27.707574996412071
//    Y 0.010/0.040 sc:       D0 = 0.10974910972247479, tau0 = 28.523397490679879
struct HandFit {
  const char* name;
  double rhos;  // g/cm3
  double Y1;    // GPa
  double Y2;    // GPa
  YieldFitForm form;
  double D0;    // GPa
  double tau0;  // 10 us
};
constexpr HandFit kHandFits[] = {
    {"sand04_printed", 2.65, 0.2, 0.4, YieldFitForm::kAsPrinted, 3.4914445264534964,
     0.19287168818767036},
    {"sand04_sc", 2.65, 0.2, 0.4, YieldFitForm::kSelfConsistent, 3.4721335420792528,
     0.23607476179975543},
    {"sand157_high_printed", 2.2, 0.0375, 0.150, YieldFitForm::kAsPrinted, 0.40934681478662567,
     117.29194241909087},
    {"sand157_high_sc", 2.2, 0.0375, 0.150, YieldFitForm::kSelfConsistent, 0.40709438701998276,
     129.03904322286991},
    {"sand157_low_printed", 2.2, 0.010, 0.040, YieldFitForm::kAsPrinted, 0.10993675359717747,
     27.707574996412071},
    {"sand157_low_sc", 2.2, 0.010, 0.040, YieldFitForm::kSelfConsistent, 0.10974910972247479,
     28.523397490679879},
};

constexpr double kEdot1 = 1e-7;  // 1e-2 1/s * 1e-5 s per model time unit
constexpr double kEdot2 = 1e-2;  // 1e3 1/s * 1e-5 s per model time unit
constexpr double kN0 = 1e4;
constexpr double kM = 1e6;

TEST(GlobalConstants, AmbientPressureAndReferenceTemperature) {
  const ver::GlobalConstants gc = ver::global_constants(sand_input());
  EXPECT_EQ(gc.p0, 1e-4);   // GPa (1 bar)
  EXPECT_EQ(gc.T0, 293.0);  // K
}

TEST(Derived, SandReferenceStateByHand) {
  const DerivedResult r = derive(sand_input());
  ASSERT_TRUE(r.errors.empty()) << ver::format_all(r.errors);
  const ver::DerivedConstants& dc = r.dc;
  // The report's air density, printed to 11 decimals (deck value T0=0.00121107266): equal to
  // within half a unit of the last printed digit, 5e-12 g/cm3 (4.1e-9 relative).
  EXPECT_NEAR(dc.rho0g, 0.00121107266, 5e-12);
  expect_rel(dc.rho0g, kRho0g, 1e-15);
  expect_rel(dc.cvg, kCvg, 1e-15);
  expect_rel(dc.cvg, 7.04534373476353e-4, 1e-13);
  expect_rel(dc.theta_init, kTheta, 1e-13);
  expect_rel(dc.c_init, kC, 1e-13);
  expect_rel(dc.G, kG, 1e-14);
  expect_rel(dc.K, kK, 1e-14);
  expect_rel(dc.poisson, kPoisson, 1e-13);
  expect_rel(dc.edot1, kEdot1, 1e-15);
  expect_rel(dc.edot2, kEdot2, 1e-15);
  EXPECT_EQ(dc.fit_form, YieldFitForm::kAsPrinted);
  // The mixture density is recovered from the phases at their reference densities.
  expect_rel(dc.theta_init * dc.rho0g + (1.0 - dc.theta_init) * 2.65, 0.4, 1e-14);
}

TEST(Derived, FusedSandReferenceStateByHand) {
  const DerivedResult r = derive(fused_sand_input(0.0375, 0.150, 0.010, 0.040));
  ASSERT_TRUE(r.errors.empty()) << ver::format_all(r.errors);
  // theta = (2.2 - 1.57)/(2.2 - 0.00121107266436) = 0.63 / 2.19878892733564 = 0.286521362813754
  expect_rel(r.dc.theta_init, 0.286521362813754, 1e-13);
  // c = theta rho0g / 1.57 = 0.000221017955578899
  expect_rel(r.dc.c_init, 0.000221017955578899, 1e-13);
  // G = 2.2 * 3.43^2 = 25.88278 GPa, K = 2.2 * 4.057^2 = 36.2103478 GPa; same Poisson ratio
  expect_rel(r.dc.G, 25.88278, 1e-14);
  expect_rel(r.dc.K, 36.2103478, 1e-14);
  expect_rel(r.dc.poisson, kPoisson, 1e-13);
}

class HandFitTest : public ::testing::TestWithParam<HandFit> {};

TEST_P(HandFitTest, MatchesHandValues) {
  const HandFit& h = GetParam();
  const double G = h.rhos * 3.43 * 3.43;  // GPa
  const auto fit = fit_relaxation(kEdot1, h.Y1, kEdot2, h.Y2, G, kN0, kM, h.form);
  ASSERT_TRUE(fit.has_value());
  expect_rel(fit->D0, h.D0, 1e-12);
  expect_rel(fit->tau0, h.tau0, 1e-12);
}

TEST_P(HandFitTest, RoundTripsRatesAndYields) {
  const HandFit& h = GetParam();
  const double G = h.rhos * 3.43 * 3.43;  // GPa
  const auto fit = fit_relaxation(kEdot1, h.Y1, kEdot2, h.Y2, G, kN0, kM, h.form);
  ASSERT_TRUE(fit.has_value());
  // Plugging the fit back into eq. 17 gives ln(edot) at both yield points.
  expect_rel(eq17_log_strain_rate(*fit, h.Y1, G, kN0, kM, h.form), std::log(kEdot1), 1e-10);
  expect_rel(eq17_log_strain_rate(*fit, h.Y2, G, kN0, kM, h.form), std::log(kEdot2), 1e-10);
  // Solving eq. 17 for Y at the two rates gives back the yields.
  expect_rel(solve_yield(*fit, kEdot1, G, kN0, kM, h.form), h.Y1, 1e-10);
  expect_rel(solve_yield(*fit, kEdot2, G, kN0, kM, h.form), h.Y2, 1e-10);
}

TEST_P(HandFitTest, DeriveFitsCompressionAndTension) {
  const HandFit& h = GetParam();
  // The hand pair as the tension pair (known answer); the compression pair stays at the
  // sand's 0.2/0.4 GPa, so the two branches get different inputs.
  VerInput in = sand_input();
  in[Key::RHOS] = h.rhos;
  if (h.rhos == 2.2) in[Key::RHO] = 1.57;
  in[Key::Y1T] = h.Y1;
  in[Key::Y2T] = h.Y2;
  const DerivedResult r = derive(in, h.form);
  ASSERT_TRUE(r.errors.empty()) << ver::format_all(r.errors);
  EXPECT_EQ(r.dc.fit_form, h.form);
  expect_rel(r.dc.tension.D0, h.D0, 1e-12);
  expect_rel(r.dc.tension.tau0, h.tau0, 1e-12);
  const double G = r.dc.G;
  // Compression from (Y1C, Y2C), tension from (Y1T, Y2T): both round-trip.
  const struct {
    RelaxationFit fit;
    double Y1, Y2;
  } pairs[] = {{r.dc.compression, in[Key::Y1C], in[Key::Y2C]},
               {r.dc.tension, in[Key::Y1T], in[Key::Y2T]}};
  for (const auto& p : pairs) {
    expect_rel(eq17_log_strain_rate(p.fit, p.Y1, G, kN0, kM, h.form), std::log(r.dc.edot1), 1e-10);
    expect_rel(eq17_log_strain_rate(p.fit, p.Y2, G, kN0, kM, h.form), std::log(r.dc.edot2), 1e-10);
    expect_rel(solve_yield(p.fit, r.dc.edot1, G, kN0, kM, h.form), p.Y1, 1e-10);
    expect_rel(solve_yield(p.fit, r.dc.edot2, G, kN0, kM, h.form), p.Y2, 1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(Eq17, HandFitTest, ::testing::ValuesIn(kHandFits),
                         [](const ::testing::TestParamInfo<HandFit>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(Derived, TensionDiffersFromCompressionWhenGiven) {
  // Run8 of Table 1: compression 37.5/150 MPa, tension 10/40 MPa (rho0 = 1.57).
  const DerivedResult r = derive(fused_sand_input(0.0375, 0.150, 0.010, 0.040));
  ASSERT_TRUE(r.errors.empty()) << ver::format_all(r.errors);
  expect_rel(r.dc.compression.D0, 0.40934681478662567, 1e-12);
  expect_rel(r.dc.compression.tau0, 117.29194241909087, 1e-12);
  expect_rel(r.dc.tension.D0, 0.10993675359717747, 1e-12);
  expect_rel(r.dc.tension.tau0, 27.707574996412071, 1e-12);
}

TEST(Derived, NegativeY1TMeansTensionEqualsCompression) {
  VerInput in = fused_sand_input(0.0375, 0.150, -1.0, 0.040);
  const DerivedResult r = derive(in);
  ASSERT_TRUE(r.errors.empty()) << ver::format_all(r.errors);
  EXPECT_EQ(r.dc.tension.tau0, r.dc.compression.tau0);
  EXPECT_EQ(r.dc.tension.D0, r.dc.compression.D0);
  expect_rel(r.dc.tension.D0, 0.40934681478662567, 1e-12);
  // Y2T is ignored: a nonsense value does not matter.
  in[Key::Y2T] = -5.0;
  const DerivedResult r2 = derive(in, YieldFitForm::kSelfConsistent);
  ASSERT_TRUE(r2.errors.empty()) << ver::format_all(r2.errors);
  EXPECT_EQ(r2.dc.tension.tau0, r2.dc.compression.tau0);
  EXPECT_EQ(r2.dc.tension.D0, r2.dc.compression.D0);
  expect_rel(r2.dc.tension.tau0, 129.03904322286991, 1e-12);
}

TEST(FitRelaxation, RateSofteningHasNoFit) {
  // Y2 < Y1 at edot2 > edot1: q1 - q2 = ln(1e5) + ln 2 - ln((1 + 0.0802)/(1 + 0.1604)) > 0 while
  // Y2 - Y1 < 0, so D0 < 0.
  for (const YieldFitForm form : {YieldFitForm::kAsPrinted, YieldFitForm::kSelfConsistent}) {
    EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.1, kG, kN0, kM, form).has_value());
  }
  VerInput in = sand_input();
  in[Key::Y2C] = 0.1;
  const DerivedResult r = derive(in);
  ASSERT_EQ(r.errors.size(), 1u) << ver::format_all(r.errors);
  EXPECT_EQ(r.errors[0].key, "Y1C");
  const std::string& msg = r.errors[0].message;
  EXPECT_NE(msg.find("no positive tau0, D0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("compression"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Y2C = 0.1 GPa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Y1C = 0.2 GPa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("D0 = -"), std::string::npos) << msg;
}

TEST(FitRelaxation, TooLargeYieldRatioHasNoFit) {
  // Y2/Y1 = 1000 (Y2 = 200 GPa), printed m = 0.8019 1/GPa:
  // q1 - q2 = ln(1e5) - ln(1000) - ln((1 + 160.37)/(1 + 0.1604)) = 11.513 - 6.908 - 4.935 < 0,
  // while Y2 - Y1 > 0, so D0 < 0. A ratio of 100 still fits: 11.513 - 4.605 - 2.631 > 0.
  for (const YieldFitForm form : {YieldFitForm::kAsPrinted, YieldFitForm::kSelfConsistent}) {
    EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 200.0, kG, kN0, kM, form).has_value());
    const auto ok = fit_relaxation(kEdot1, 0.2, kEdot2, 20.0, kG, kN0, kM, form);
    ASSERT_TRUE(ok.has_value());
    EXPECT_GT(ok->D0, 0.0);
  }
  VerInput in = sand_input();
  in[Key::Y2T] = 200.0;
  const DerivedResult r = derive(in);
  ASSERT_EQ(r.errors.size(), 1u) << ver::format_all(r.errors);
  EXPECT_EQ(r.errors[0].key, "Y1T");
  EXPECT_NE(r.errors[0].message.find("tension"), std::string::npos) << r.errors[0].message;
  EXPECT_NE(r.errors[0].message.find("Y2T = 200 GPa"), std::string::npos) << r.errors[0].message;
  // The compression fit is still there.
  expect_rel(r.dc.compression.D0, 3.4914445264534964, 1e-12);
}

TEST(FitRelaxation, DegenerateAndInvalidInputs) {
  const YieldFitForm f = YieldFitForm::kAsPrinted;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot1, 0.4, kG, kN0, kM, f));  // equal rates
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.2, kG, kN0, kM, f));  // equal yields
  EXPECT_FALSE(fit_relaxation(0.0, 0.2, kEdot2, 0.4, kG, kN0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, -0.2, kEdot2, 0.4, kG, kN0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.0, kG, kN0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, 0.0, kN0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, -1.0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, kN0, -1.0, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, inf, 0.4, kG, kN0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, nan, kEdot2, 0.4, kG, kN0, kM, f));
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, kN0, nan, f));
  // Nearly equal yields: D0 = 11.5 * 0.04 / (sqrt(3/2) 1e-7) = 3.8e6 GPa, L = ln(tau0/N0)
  // about -2.3e7, so tau0 = N0 exp(L) underflows to 0.
  EXPECT_FALSE(fit_relaxation(kEdot1, 0.2, kEdot2, 0.2000001, kG, kN0, kM, f));
  // M = 0 is allowed (no defect multiplication); then both forms coincide.
  const auto p = fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, kN0, 0.0, f);
  const auto s =
      fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, kN0, 0.0, YieldFitForm::kSelfConsistent);
  ASSERT_TRUE(p && s);
  EXPECT_EQ(p->tau0, s->tau0);
  EXPECT_EQ(p->D0, s->D0);
  // With M = 0: D0 = (ln(1e5) - ln 2) 0.08 / (sqrt(3/2) 0.2) = 10.819778284410283 * 0.4 /
  // 1.224744871391589 = 3.53372479024682 GPa
  expect_rel(p->D0, (std::log(1e5) - std::log(2.0)) * 0.4 / std::sqrt(1.5), 1e-14);
  expect_rel(p->D0, 3.53372479024682, 1e-13);
}

TEST(Derived, EqualRatesIsOneDiagnostic) {
  VerInput in = sand_input();
  in[Key::LGEP2] = -2.0;
  const DerivedResult r = derive(in);
  ASSERT_EQ(r.errors.size(), 1u) << ver::format_all(r.errors);
  EXPECT_EQ(r.errors[0].key, "LGEP2");
  EXPECT_NE(r.errors[0].message.find("no positive tau0, D0"), std::string::npos);
}

TEST(Derived, NeverThrowsOnGarbage) {
  VerInput in;  // all zeros
  DerivedResult r;
  EXPECT_NO_THROW(r = derive(in));
  EXPECT_FALSE(r.errors.empty());
  for (double& v : in.ui) v = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(r = derive(in, YieldFitForm::kSelfConsistent));
  EXPECT_FALSE(r.errors.empty());
  // RHO outside (rho0g, RHOS) is named.
  VerInput dense = sand_input();
  dense[Key::RHO] = 3.0;
  r = derive(dense);
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].key, "RHO");
}

TEST(FitForms, SelfConsistentDiffersFromPrinted) {
  const auto p = fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, kN0, kM, YieldFitForm::kAsPrinted);
  const auto s =
      fit_relaxation(kEdot1, 0.2, kEdot2, 0.4, kG, kN0, kM, YieldFitForm::kSelfConsistent);
  ASSERT_TRUE(p && s);
  // 0.19287 vs 0.23607 (10 us): differ by 22 %.
  EXPECT_GT(std::fabs(s->tau0 - p->tau0), 0.1 * p->tau0);
  EXPECT_NE(s->D0, p->D0);
}

TEST(FitForms, MTermDifferenceIsAsExpected) {
  // For one fit, the two right-hand sides of eq. 17 differ by the M terms only:
  //   ln(1 + m_sc Y) - ln(1 + m_p Y), m_p = M/(2 N0)/(2G) = 50/62.35397 = 0.801873561539065,
  //   m_sc = (M/N0) sqrt(2/3)/(2G) = 100 * 0.816496580927726 / 62.35397 = 1.30945404266597.
  // Y = 0.2: ln(1.26189080853319 / 1.16037471230781) = 0.0838682570112578
  // Y = 0.4: ln(1.52378161706639 / 1.32074942461563) = 0.142995829695953
  const RelaxationFit fit{0.19287168818767036, 3.4914445264534964};
  const double d02 = eq17_log_strain_rate(fit, 0.2, kG, kN0, kM, YieldFitForm::kSelfConsistent) -
                     eq17_log_strain_rate(fit, 0.2, kG, kN0, kM, YieldFitForm::kAsPrinted);
  const double d04 = eq17_log_strain_rate(fit, 0.4, kG, kN0, kM, YieldFitForm::kSelfConsistent) -
                     eq17_log_strain_rate(fit, 0.4, kG, kN0, kM, YieldFitForm::kAsPrinted);
  expect_rel(d02, 0.0838682570112578, 1e-12);
  expect_rel(d04, 0.142995829695953, 1e-12);
  // Direct evaluation of the printed right-hand side at Y = 0.2 by hand:
  // ln(0.2/62.35397) - ln(0.19287168818767036/1e4) - 3.4914445264534964 sqrt(1.5)/0.2
  //   + ln(1.16037471230781) = ln(1e-7) = -16.1180956509583
  expect_rel(eq17_log_strain_rate(fit, 0.2, kG, kN0, kM, YieldFitForm::kAsPrinted),
             -16.1180956509583, 1e-12);
}

TEST(FitForms, PrintedFitUnderestimatesSelfConsistentFlowStress) {
  // docs/model.md section 2: with the printed fit, the stationary uniaxial-stress flow stress of
  // eq. 15 (the self-consistent eq. 17) is about 0.4 % below Y1 and 1.2 % below Y2. 40-digit root
  // of the self-consistent eq. 17 with the printed fit: Y = 0.199260078786552 GPa at 1e-2 1/s
  // (-0.370 %) and 0.395299207050299 GPa at 1e3 1/s (-1.175 %).
  const RelaxationFit fit{0.19287168818767036, 3.4914445264534964};
  const YieldFitForm sc = YieldFitForm::kSelfConsistent;
  expect_rel(solve_yield(fit, kEdot1, kG, kN0, kM, sc), 0.199260078786552, 1e-10);
  expect_rel(solve_yield(fit, kEdot2, kG, kN0, kM, sc), 0.395299207050299, 1e-10);
}

}  // namespace
