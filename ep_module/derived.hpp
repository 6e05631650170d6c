// Global constants (GC) and derived constants (DC) of the VER model, in model units
// (cm, g, 10 us, K; velocity km/s, pressure GPa, specific energy (km/s)^2).
#pragma once

#include <optional>
#include <vector>

#include "ep_module/diagnostic.hpp"
#include "ep_module/vp_keys.hpp"

namespace ver {

/// Reference temperature of both phases, K (docs/model.md section 2: a global constant).
inline constexpr double kReferenceTemperatureK = 293.0;

struct GlobalConstants {
  double p0 = 0.0;                     // ambient pressure, GPa (from PRS0)
  double T0 = kReferenceTemperatureK;  // reference temperature, K
};

/// Which form of eq. 17 is used for the relaxation-time fit.
enum class YieldFitForm {
  kAsPrinted,       // eq. 17 as printed: M term ln(1 + (M / 2 N0) (Y / 2G))
  kSelfConsistent,  // M term with eps = s / 2G, s = sqrt(2/3) Y: ln(1 + (M / N0) sqrt(2/3) Y / 2G)
};

/// tau0 (model time units, 10 us) and D0 (GPa) of eq. 15 fitted by eq. 17.
struct RelaxationFit {
  double tau0 = 0.0;
  double D0 = 0.0;
};

struct DerivedConstants {
  double rho0g = 0.0;       // gas reference density g p0 / c0^2, g/cm3
  double cvg = 0.0;         // gas specific heat c0^2 / (g (g-1) T0), (km/s)^2/K
  double c_init = 0.0;      // initial mass concentration of the gas
  double theta_init = 0.0;  // initial volume concentration of the gas
  double K = 0.0;           // solid bulk modulus rho0s a0^2, GPa
  double G = 0.0;           // solid shear modulus rho0s b0^2, GPa
  double poisson = 0.0;     // (3K - 2G) / (2 (3K + G))
  double edot1 = 0.0;       // 10^LGEP1 1/s in model units (1 / 10 us)
  double edot2 = 0.0;       // 10^LGEP2 1/s in model units
  RelaxationFit compression;
  RelaxationFit tension;  // equals compression when Y1T < 0
  YieldFitForm fit_form = YieldFitForm::kAsPrinted;
};

GlobalConstants global_constants(const VerInput& in);

/// Fit of eq. 17 through (edot1, Y1) and (edot2, Y2); nullopt when no positive tau0, D0 exist.
std::optional<RelaxationFit> fit_relaxation(double edot1, double Y1, double edot2, double Y2,
                                            double G, double N0, double M, YieldFitForm form);

/// Right-hand side of eq. 17: ln(edot) at yield Y for a given fit.
double eq17_log_strain_rate(const RelaxationFit& fit, double Y, double G, double N0, double M,
                            YieldFitForm form);

/// Derived constants; diagnostics (key named) when a fit has no physical solution.
struct DerivedResult {
  DerivedConstants dc;
  std::vector<Diagnostic> errors;
};
DerivedResult derive(const VerInput& in, YieldFitForm form = YieldFitForm::kAsPrinted);

}  // namespace ver
