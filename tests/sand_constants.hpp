// The report's sand (5.1) as EOS constants written out by hand, so that the EOS tests do not
// depend on the VP_data reader or the derived-constant code (those have tests of their own).
#pragma once

#include "eos_module/constants.hpp"
#include "eos_module/mixture.hpp"

namespace ver::test {

inline constexpr double kP0 = 1.0e-4;  // 1 bar in GPa
inline constexpr double kT0 = 293.0;   // K
inline constexpr double kC0g = 0.34;   // km/s
inline constexpr double kGamG = 1.4;
inline constexpr double kRho0 = 0.4;                                         // g/cm3
inline constexpr double kRho0s = 2.65;                                       // g/cm3
inline constexpr double kRho0g = kGamG * kP0 / (kC0g * kC0g);                // 0.00121107266 g/cm3
inline constexpr double kCvg = kC0g * kC0g / (kGamG * (kGamG - 1.0) * kT0);  // (km/s)^2/K
inline constexpr double kTheta0 = (kRho0s - kRho0) / (kRho0s - kRho0g);
inline constexpr double kC0 = kTheta0 * kRho0g / kRho0;

inline eos::MixtureConstants sand() {
  eos::MixtureConstants k;
  k.gas = {kRho0g, kGamG, kCvg, kT0};
  k.solid = {kRho0s, 4.057, 3.43, 0.1, 1.0, 0.55, 7.5e-4, kT0, kP0};
  return k;
}

inline eos::MixtureIsv reference_isv() {
  eos::MixtureIsv isv;
  isv.c = kC0;
  isv.theta = kTheta0;
  return isv;
}

}  // namespace ver::test
