// One place for every unit conversion of the product.
//
// Three unit systems are in play:
//  - model units (the VP_data input units of the report, 4.1.3, used inside the library):
//    length cm, mass g, time 10 microseconds, temperature K; so velocity km/s, pressure GPa,
//    density g/cm3, specific energy (km/s)^2 = kJ/g = MJ/kg;
//  - SI: m, kg, s, K;
//  - CTH host units: cgs (cm, g, s) with temperature in eV.
// A quantity is described by its dimension exponents (length, mass, time, temperature), the
// first four entries of the MIG RDIM vector; a conversion factor is the product of the base
// factors raised to those exponents.
#pragma once

#include <array>
#include <cmath>

namespace ver::units {

struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  int temperature = 0;
  constexpr bool operator==(const Dimension&) const = default;
};

inline constexpr Dimension kDimensionless{0, 0, 0, 0};
inline constexpr Dimension kLength{1, 0, 0, 0};
inline constexpr Dimension kTime{0, 0, 1, 0};
inline constexpr Dimension kTemperature{0, 0, 0, 1};
inline constexpr Dimension kDensity{-3, 1, 0, 0};
inline constexpr Dimension kVelocity{1, 0, -1, 0};
inline constexpr Dimension kPressure{-1, 1, -2, 0};
inline constexpr Dimension kSpecificEnergy{2, 0, -2, 0};
inline constexpr Dimension kSpecificEntropy{2, 0, -2, -1};  // also specific heat
inline constexpr Dimension kStrainRate{0, 0, -1, 0};
inline constexpr Dimension kSpecificStrain{3, -1, 0, 0};  // strain / density (e_ij, lambda_ij)
inline constexpr Dimension kConductivity{1, 1, -3, -1};   // W/(m K)
inline constexpr Dimension kCompactionRate{-2, 0, 1, 0};  // psi00: time / length^2 (s/m^2)

/// Size of each base unit of a system, expressed in SI base units.
struct System {
  double length_m;
  double mass_kg;
  double time_s;
  double temperature_K;
};

inline constexpr double kKelvinPerElectronVolt = 11604.51812;  // K per eV (CODATA 2018)

inline constexpr System kSI{1.0, 1.0, 1.0, 1.0};
/// cm, g, 10 us, K (report 4.1.3).
inline constexpr System kModel{1.0e-2, 1.0e-3, 1.0e-5, 1.0};
/// CTH: cm, g, s, eV.
inline constexpr System kHost{1.0e-2, 1.0e-3, 1.0, kKelvinPerElectronVolt};

namespace detail {
constexpr double ipow(double base, int exponent) {
  double result = 1.0;
  const int n = exponent < 0 ? -exponent : exponent;
  for (int i = 0; i < n; ++i) result *= base;
  return exponent < 0 ? 1.0 / result : result;
}
}  // namespace detail

/// Size of one unit of dimension `d` of system `s`, in SI.
constexpr double to_si(Dimension d, System s) {
  return detail::ipow(s.length_m, d.length) * detail::ipow(s.mass_kg, d.mass) *
         detail::ipow(s.time_s, d.time) * detail::ipow(s.temperature_K, d.temperature);
}

/// Factor f such that value_in_`to` = f * value_in_`from` for a quantity of dimension `d`.
constexpr double factor(Dimension d, System from, System to) {
  return to_si(d, from) / to_si(d, to);
}

constexpr double convert(double value, Dimension d, System from, System to) {
  return value * factor(d, from, to);
}

/// Strain rates in VP_data are decimal logarithms of 1/s (LGEP1, LGEP2): model-unit rate.
inline double strain_rate_from_log10_per_second(double log10_rate) {
  return convert(std::pow(10.0, log10_rate), kStrainRate, kSI, kModel);
}

}  // namespace ver::units
