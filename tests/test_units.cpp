// Tests of the unit conversions (common/units.hpp) against hand values.
// Model: cm, g, 10 us, K. Host (CTH): cm, g, s, eV. SI: m, kg, s, K.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "common/units.hpp"

namespace {

namespace u = ver::units;

void expect_rel(double actual, double expected, double rel_tol = 1e-15) {
  EXPECT_NEAR(actual, expected, rel_tol * std::fabs(expected))
      << "actual " << actual << " expected " << expected;
}

TEST(Units, KelvinPerElectronVolt) {
  // CODATA 2018: 1 eV / k_B = 11604.51812 K.
  EXPECT_EQ(u::kKelvinPerElectronVolt, 11604.51812);
  expect_rel(u::factor(u::kTemperature, u::kHost, u::kSI), 11604.51812);
  expect_rel(u::factor(u::kTemperature, u::kSI, u::kHost), 1.0 / 11604.51812);
  // Model temperature is K.
  EXPECT_EQ(u::factor(u::kTemperature, u::kModel, u::kSI), 1.0);
}

TEST(Units, Pressure) {
  // 1 GPa (model: g / (cm (10 us)^2) = 1e-3 kg / (1e-2 m * 1e-10 s^2) = 1e9 Pa).
  expect_rel(u::factor(u::kPressure, u::kModel, u::kSI), 1e9);
  // 1 dyn/cm2 = 0.1 Pa, so 1 GPa = 1e10 dyn/cm2 (host).
  expect_rel(u::factor(u::kPressure, u::kModel, u::kHost), 1e10);
  expect_rel(u::factor(u::kPressure, u::kHost, u::kSI), 0.1);
}

TEST(Units, Velocity) {
  // 1 cm / 10 us = 1e3 m/s = 1 km/s = 1e5 cm/s.
  expect_rel(u::factor(u::kVelocity, u::kModel, u::kSI), 1e3);
  expect_rel(u::factor(u::kVelocity, u::kModel, u::kHost), 1e5);
}

TEST(Units, SpecificEnergy) {
  // 1 (km/s)^2 = 1e6 m^2/s^2 = 1e6 J/kg; 1 J/kg = 1e7 erg / 1e3 g = 1e4 erg/g, so 1e10 erg/g.
  expect_rel(u::factor(u::kSpecificEnergy, u::kModel, u::kSI), 1e6);
  expect_rel(u::factor(u::kSpecificEnergy, u::kModel, u::kHost), 1e10);
}

TEST(Units, Density) {
  // 1 g/cm3 = 1e-3 kg / 1e-6 m^3 = 1000 kg/m3; host density is g/cm3 as well.
  expect_rel(u::factor(u::kDensity, u::kModel, u::kSI), 1000.0);
  expect_rel(u::factor(u::kDensity, u::kModel, u::kHost), 1.0);
}

TEST(Units, SpecificHeat) {
  // 1 (km/s)^2/K = 1e6 J/(kg K) = 1e10 erg/(g K) = 1e10 * 11604.51812 erg/(g eV).
  expect_rel(u::factor(u::kSpecificEntropy, u::kModel, u::kSI), 1e6);
  expect_rel(u::factor(u::kSpecificEntropy, u::kModel, u::kHost), 1e10 * 11604.51812);
  // The sand's cvs = 7.5e-4 (km/s)^2/K = 750 J/(kg K) (report 5.1: 0.75 J/(g K)).
  expect_rel(u::convert(7.5e-4, u::kSpecificEntropy, u::kModel, u::kSI), 750.0);
}

TEST(Units, TimeAndStrainRate) {
  // 1 model time unit = 10 us = 1e-5 s.
  expect_rel(u::factor(u::kTime, u::kModel, u::kSI), 1e-5);
  expect_rel(u::factor(u::kTime, u::kModel, u::kHost), 1e-5);
  // 1/s = 1e-5 per model time unit.
  expect_rel(u::factor(u::kStrainRate, u::kSI, u::kModel), 1e-5);
  expect_rel(u::factor(u::kStrainRate, u::kHost, u::kModel), 1e-5);
  // 10^3 1/s = 1e3 * 1e-5 = 1e-2 per 10 us; 10^-2 1/s = 1e-7 per 10 us.
  expect_rel(u::strain_rate_from_log10_per_second(3.0), 1e-2);
  expect_rel(u::strain_rate_from_log10_per_second(-2.0), 1e-7);
  expect_rel(u::strain_rate_from_log10_per_second(0.0), 1e-5);
}

TEST(Units, Conductivity) {
  // 1 model unit = g cm / (10 us)^3 / K = 1e-3 kg * 1e-2 m / 1e-15 s^3 / K = 1e10 W/(m K),
  // so 1 W/(m K) = 1e-10 model units (air 0.025 W/(m K) -> 2.5e-12, report 5.1).
  expect_rel(u::factor(u::kConductivity, u::kSI, u::kModel), 1e-10);
  expect_rel(u::convert(0.025, u::kConductivity, u::kSI, u::kModel), 2.5e-12);
  expect_rel(u::convert(2.0, u::kConductivity, u::kSI, u::kModel), 2e-10);
}

TEST(Units, CompactionRate) {
  // psi00: 1 model unit = 10 us / cm^2 = 1e-5 s / 1e-4 m^2 = 0.1 s/m^2, so 1 s/m^2 = 10 model
  // units (report 5.1: 15 s/m^2 -> 150).
  expect_rel(u::factor(u::kCompactionRate, u::kSI, u::kModel), 10.0);
  expect_rel(u::convert(15.0, u::kCompactionRate, u::kSI, u::kModel), 150.0);
}

TEST(Units, LengthAndSpecificStrain) {
  // 1 cm = 1e-2 m in model and host.
  expect_rel(u::factor(u::kLength, u::kModel, u::kSI), 1e-2);
  EXPECT_EQ(u::factor(u::kLength, u::kModel, u::kHost), 1.0);
  // e_ij is strain / density: 1 cm3/g = 1e-3 m3/kg.
  expect_rel(u::factor(u::kSpecificStrain, u::kModel, u::kSI), 1e-3);
  EXPECT_EQ(u::factor(u::kDimensionless, u::kModel, u::kHost), 1.0);
}

TEST(Units, RoundTripsModelHostSiModel) {
  constexpr std::array<u::Dimension, 13> dims{
      u::kDimensionless,  u::kLength,       u::kTime,           u::kTemperature,     u::kDensity,
      u::kVelocity,       u::kPressure,     u::kSpecificEnergy, u::kSpecificEntropy, u::kStrainRate,
      u::kSpecificStrain, u::kConductivity, u::kCompactionRate};
  for (const u::Dimension& d : dims) {
    for (const double x : {1.0, 0.4, 293.0, 3.43e-7, 1.7e12}) {
      const double host = u::convert(x, d, u::kModel, u::kHost);
      const double si = u::convert(host, d, u::kHost, u::kSI);
      const double back = u::convert(si, d, u::kSI, u::kModel);
      expect_rel(back, x, 1e-15);
    }
  }
}

TEST(Units, FactorsAreConstexpr) {
  static_assert(u::factor(u::kDensity, u::kModel, u::kHost) == 1.0);
  static_assert(u::detail::ipow(10.0, -2) == 1.0 / 100.0);
  static_assert(u::detail::ipow(2.0, 3) == 8.0);
  static_assert(u::kPressure == u::Dimension{-1, 1, -2, 0});
  SUCCEED();
}

}  // namespace
