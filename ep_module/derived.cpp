// Global constants (GC) and derived constants (DC) of the VER model (report 3.1, 3.2, 4.2;
// docs/model.md sections 2 and 5). Model units throughout: cm, g, 10 us, K; velocity km/s, pressure
// GPa, specific energy (km/s)^2, time unit 1e-5 s.
#include "ep_module/derived.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "common/units.hpp"

namespace ver {

namespace {

constexpr double kSqrt3Over2 = std::numbers::sqrt3 / std::numbers::sqrt2;  // sqrt(3/2), eq. 17
constexpr double kSqrt2Over3 = std::numbers::sqrt2 / std::numbers::sqrt3;  // sqrt(2/3), eq. 15

bool positive_finite(double x) {
  return std::isfinite(x) && x > 0.0;
}

/// Coefficient m (1/GPa) of the M term ln(1 + m Y) of eq. 17.
/// As printed: (M / 2 N0) (Y / 2G), i.e. eps = Y / 4G.
/// Self-consistent: eps = s / 2G (eq. 15) with s = sqrt(2/3) Y in uniaxial stress, so
/// M eps / N0 = (M / N0) sqrt(2/3) Y / 2G.
double m_term_coefficient(double G, double N0, double M, YieldFitForm form) {
  const double two_G = 2.0 * G;  // GPa
  switch (form) {
    case YieldFitForm::kSelfConsistent:
      return (M / N0) * kSqrt2Over3 / two_G;
    case YieldFitForm::kAsPrinted:
    default:
      return M / (2.0 * N0) / two_G;
  }
}

/// Why a fit has no physical solution (kNone: it has one).
enum class FitFailure {
  kNone,
  kBadArgument,    // a non-positive or non-finite input (M may be 0)
  kEqualRates,     // edot1 == edot2: the two points do not determine two unknowns
  kEqualYields,    // Y1 == Y2 at different rates: D0 would be infinite
  kNonPositiveD0,  // D0 <= 0 (or not finite)
  kBadTau0,        // tau0 overflows, underflows to 0 or is not finite
};

struct FitOutcome {
  RelaxationFit fit;
  FitFailure failure = FitFailure::kNone;
};

/// Eq. 17 written for the two unknowns L = ln(tau0 / N0) and D0 at the points i = 1, 2:
///   q_i = ln(Y_i / 2G) + ln(1 + m Y_i) - ln(edot_i) = L + sqrt(3/2) D0 / Y_i.
/// Subtracting the two equations eliminates L:
///   q1 - q2 = sqrt(3/2) D0 (Y2 - Y1) / (Y1 Y2),
///   q1 - q2 = ln(edot2 / edot1) - ln(Y2 / Y1) - ln((1 + m Y2) / (1 + m Y1)),
/// where the logarithms of ratios are evaluated with log1p of the (exactly formed)
/// differences, so that close yields do not lose digits:
///   ln(Y2 / Y1) = log1p((Y2 - Y1) / Y1),
///   ln((1 + m Y2) / (1 + m Y1)) = log1p(m (Y2 - Y1) / (1 + m Y1)).
/// Then L is the mean of q_i - sqrt(3/2) D0 / Y_i over both points and tau0 = N0 exp(L).
FitOutcome fit_eq17(double edot1, double Y1, double edot2, double Y2, double G, double N0, double M,
                    YieldFitForm form) {
  FitOutcome out;
  if (!positive_finite(edot1) || !positive_finite(edot2) || !positive_finite(Y1) ||
      !positive_finite(Y2) || !positive_finite(G) || !positive_finite(N0) || !std::isfinite(M) ||
      M < 0.0) {
    out.failure = FitFailure::kBadArgument;
    return out;
  }
  if (edot1 == edot2) {
    out.failure = FitFailure::kEqualRates;
    return out;
  }
  if (Y1 == Y2) {
    out.failure = FitFailure::kEqualYields;
    return out;
  }
  const double m = m_term_coefficient(G, N0, M, form);  // 1/GPa
  const double dY = Y2 - Y1;                            // GPa
  const double log_rate_ratio = std::log(edot2 / edot1);
  const double log_yield_ratio = std::log1p(dY / Y1);
  const double log_m_ratio = std::log1p(m * dY / (1.0 + m * Y1));
  const double q1_minus_q2 = log_rate_ratio - log_yield_ratio - log_m_ratio;
  const double D0 = q1_minus_q2 * (Y1 * Y2) / (kSqrt3Over2 * dY);  // GPa
  if (!std::isfinite(D0) || D0 <= 0.0) {
    out.fit.D0 = D0;
    out.failure = FitFailure::kNonPositiveD0;
    return out;
  }
  const double two_G = 2.0 * G;
  const double q1 = std::log(Y1 / two_G) + std::log1p(m * Y1) - std::log(edot1);
  const double q2 = std::log(Y2 / two_G) + std::log1p(m * Y2) - std::log(edot2);
  const double L = 0.5 * ((q1 - kSqrt3Over2 * D0 / Y1) + (q2 - kSqrt3Over2 * D0 / Y2));
  const double tau0 = N0 * std::exp(L);  // model time units (10 us)
  out.fit = RelaxationFit{tau0, D0};
  if (!positive_finite(tau0)) out.failure = FitFailure::kBadTau0;
  return out;
}

/// The diagnostic of a failed fit; `which` is "compression" or "tension", the keys name the
/// yield pair (e.g. "Y1C", "Y2C").
Diagnostic fit_diagnostic(const FitOutcome& outcome, std::string_view which, std::string_view key1,
                          std::string_view key2, const VerInput& in, double Y1, double Y2, double G,
                          YieldFitForm form) {
  const std::string points = fmt::format(
      "{} = {} GPa at 10^{} 1/s and {} = {} GPa at 10^{} 1/s (G = {} GPa, N0 = {}, "
      "M = {}, eq. 17 {})",
      key1, Y1, in[Key::LGEP1], key2, Y2, in[Key::LGEP2], G, in[Key::AN2], in[Key::AM2],
      form == YieldFitForm::kAsPrinted ? "as printed" : "self-consistent");
  std::string why;
  std::string key{key1};
  switch (outcome.failure) {
    case FitFailure::kBadArgument:
      if (!positive_finite(Y1)) {
        why = fmt::format("{} = {} GPa must be positive and finite", key1, Y1);
      } else if (!positive_finite(Y2)) {
        key = key2;
        why = fmt::format("{} = {} GPa must be positive and finite", key2, Y2);
      } else if (!positive_finite(G)) {
        key = "B0S";
        why =
            fmt::format("the shear modulus G = RHOS B0S^2 = {} GPa must be positive and finite", G);
      } else if (!positive_finite(in[Key::AN2])) {
        key = "AN2";
        why = fmt::format("AN2 = {} must be positive and finite", in[Key::AN2]);
      } else if (!std::isfinite(in[Key::AM2]) || in[Key::AM2] < 0.0) {
        key = "AM2";
        why = fmt::format("AM2 = {} must be non-negative and finite", in[Key::AM2]);
      } else {
        key = "LGEP1";
        why = fmt::format(
            "the strain rates 10^LGEP1 = 10^{} and 10^LGEP2 = 10^{} 1/s must be "
            "positive and finite",
            in[Key::LGEP1], in[Key::LGEP2]);
      }
      break;
    case FitFailure::kEqualRates:
      why = "LGEP1 equals LGEP2, so the two points cannot determine two constants";
      key = "LGEP2";
      break;
    case FitFailure::kEqualYields:
      why = "the two yields are equal at different strain rates, which needs an infinite D0";
      break;
    case FitFailure::kNonPositiveD0:
      why = fmt::format(
          "the fit gives D0 = {} GPa <= 0 (the yield must rise with the strain rate, and by less "
          "than the rate-independent terms of eq. 17 allow)",
          outcome.fit.D0);
      break;
    case FitFailure::kBadTau0:
      why =
          fmt::format("the fit gives tau0 = {} (10 us), not a positive finite number (D0 = {} GPa)",
                      outcome.fit.tau0, outcome.fit.D0);
      break;
    case FitFailure::kNone:
    default:
      break;
  }
  return Diagnostic{"", 0, key,
                    fmt::format("no positive tau0, D0 of eq. 15 fit the two {} yield points {}: {}",
                                which, points, why)};
}

}  // namespace

GlobalConstants global_constants(const VerInput& in) {
  GlobalConstants gc;
  gc.p0 = in[Key::PRS0];           // GPa
  gc.T0 = kReferenceTemperatureK;  // K
  return gc;
}

std::optional<RelaxationFit> fit_relaxation(double edot1, double Y1, double edot2, double Y2,
                                            double G, double N0, double M, YieldFitForm form) {
  const FitOutcome outcome = fit_eq17(edot1, Y1, edot2, Y2, G, N0, M, form);
  if (outcome.failure != FitFailure::kNone) return std::nullopt;
  return outcome.fit;
}

// Eq. 17: ln(edot) = ln(Y/2G) - ln(tau0/N0) - (D0/Y) sqrt(3/2) + ln(1 + m Y), m as above.
double eq17_log_strain_rate(const RelaxationFit& fit, double Y, double G, double N0, double M,
                            YieldFitForm form) {
  const double m = m_term_coefficient(G, N0, M, form);  // 1/GPa
  return std::log(Y / (2.0 * G)) - (std::log(fit.tau0) - std::log(N0)) - kSqrt3Over2 * fit.D0 / Y +
         std::log1p(m * Y);
}

DerivedResult derive(const VerInput& in, YieldFitForm form) {
  DerivedResult result;
  DerivedConstants& dc = result.dc;
  const GlobalConstants gc = global_constants(in);
  dc.fit_form = form;

  // Gas reference state (eq. 14, corrected per the errata of docs/model.md): rho0g = g p0 / c0^2
  // (g/cm3, GPa / (km/s)^2 = g/cm3) and c0^2 = g (g-1) cvg T0, so cvg = c0^2 / (g (g-1) T0),
  // (km/s)^2/K.
  const double g = in[Key::GAMG];
  const double c0g = in[Key::C0G];  // km/s
  dc.rho0g = g * gc.p0 / (c0g * c0g);
  dc.cvg = c0g * c0g / (g * (g - 1.0) * gc.T0);

  // Initial concentrations (eq. 6 with both phases at their reference densities):
  // rho0 = theta rho0g + (1 - theta) rho0s, c = theta rho0g / rho0.
  const double rho0 = in[Key::RHO];    // g/cm3
  const double rho0s = in[Key::RHOS];  // g/cm3
  dc.theta_init = (rho0s - rho0) / (rho0s - dc.rho0g);
  dc.c_init = dc.theta_init * dc.rho0g / rho0;
  if (!(dc.theta_init > 0.0 && dc.theta_init < 1.0)) {
    result.errors.push_back(Diagnostic{
        "", 0, "RHO",
        fmt::format("RHO = {} g/cm3 must lie strictly between the gas reference density rho0g = {} "
                    "g/cm3 and RHOS = {} g/cm3 (initial theta = {} is not in (0, 1))",
                    rho0, dc.rho0g, rho0s, dc.theta_init)});
  }

  // Solid moduli at the reference state (eq. 11), GPa. K = rho0s a0^2 = 43.6 GPa for the
  // report's sand (a0 = 4.057 km/s), although report 5.1 quotes 37.2 GPa: the EOS is written
  // in a0, so a0 as given is used (errata of docs/model.md). G = rho0s b0^2 = 31.18 GPa.
  const double a0 = in[Key::C0S];  // km/s
  const double b0 = in[Key::B0S];  // km/s
  dc.K = rho0s * a0 * a0;
  dc.G = rho0s * b0 * b0;
  dc.poisson = (3.0 * dc.K - 2.0 * dc.G) / (2.0 * (3.0 * dc.K + dc.G));

  // Yield strain rates: 10^LGEP 1/s in model units (1 / 10 us).
  dc.edot1 = units::strain_rate_from_log10_per_second(in[Key::LGEP1]);
  dc.edot2 = units::strain_rate_from_log10_per_second(in[Key::LGEP2]);

  // Relaxation constants of eq. 15 fitted by eq. 17 (report 3.2). When eq. 17 is used as
  // printed, its M term corresponds to eps = Y/4G rather than eps = s/2G of eq. 15; the
  // stationary uniaxial-stress flow stress of eq. 15 then comes out about 0.4 % (1e-2 1/s)
  // and 1.2 % (1e3 1/s) below Y1 and Y2 for the report's sand (docs/model.md section 2).
  const double N0 = in[Key::AN2];
  const double M = in[Key::AM2];
  const FitOutcome compression =
      fit_eq17(dc.edot1, in[Key::Y1C], dc.edot2, in[Key::Y2C], dc.G, N0, M, form);
  if (compression.failure == FitFailure::kNone) {
    dc.compression = compression.fit;
  } else {
    result.errors.push_back(fit_diagnostic(compression, "compression", "Y1C", "Y2C", in,
                                           in[Key::Y1C], in[Key::Y2C], dc.G, form));
  }

  // Y1T < 0 means "tension = compression" (report 4.1.3).
  if (in[Key::Y1T] < 0.0) {
    dc.tension = dc.compression;
  } else {
    const FitOutcome tension =
        fit_eq17(dc.edot1, in[Key::Y1T], dc.edot2, in[Key::Y2T], dc.G, N0, M, form);
    if (tension.failure == FitFailure::kNone) {
      dc.tension = tension.fit;
    } else if (!(compression.failure == FitFailure::kEqualRates &&
                 tension.failure == FitFailure::kEqualRates)) {
      // (equal rates are reported once, with the compression pair)
      result.errors.push_back(fit_diagnostic(tension, "tension", "Y1T", "Y2T", in, in[Key::Y1T],
                                             in[Key::Y2T], dc.G, form));
    }
  }
  return result;
}

}  // namespace ver
