// Constants of the phase equations of state, in model units (cm, g, 10 us, K; velocity km/s,
// pressure GPa, specific energy (km/s)^2, specific heat (km/s)^2/K).
#pragma once

namespace ver::eos {

/// Ideal gas of eq. 14 (corrected, errata of docs/model.md): e1 = cv T0 (delta^(g-1) exp(S1/cv) -
/// 1).
struct GasConstants {
  double rho0 = 0.0;   // reference density rho0g, g/cm3
  double gamma = 0.0;  // polytropic exponent g
  double cv = 0.0;     // specific heat cvg, (km/s)^2/K
  double T0 = 0.0;     // reference temperature, K
};

/// Solid of eq. 11 and 13.
struct SolidConstants {
  double rho0 = 0.0;   // reference density rho0s, g/cm3
  double a0 = 0.0;     // bulk sound velocity, km/s
  double b0 = 0.0;     // shear sound velocity, km/s
  double alpha = 0.0;  // bulk modulus exponent alpha0
  double beta = 0.0;   // shear modulus exponent beta0
  double gamma = 0.0;  // Grueneisen coefficient gamma0
  double cv = 0.0;     // specific heat cvs, (km/s)^2/K
  double T0 = 0.0;     // reference temperature, K
  double p0 = 0.0;     // ambient pressure, GPa
};

struct MixtureConstants {
  GasConstants gas;      // phase 1
  SolidConstants solid;  // phase 2
};

}  // namespace ver::eos
