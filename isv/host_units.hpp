// Conversion factors between model units (cm, g, 10 us, K) and the host units of the ABI
// (CTH: cgs with temperature in eV) for every quantity that crosses the Fortran interface.
// All are derived from common/units.hpp, the one place that knows the unit systems.
#pragma once

#include "common/units.hpp"

namespace ver::isv {

/// value_host = value_model * to_host; value_model = value_host * to_model.
struct Factor {
  double to_host;
  double to_model;
};

constexpr Factor host_factor(units::Dimension d) {
  return {units::factor(d, units::kModel, units::kHost),
          units::factor(d, units::kHost, units::kModel)};
}

namespace dim {
inline constexpr units::Dimension kPressurePerTemperature{-1, 1, -2, -1};  // (dp/dT)_rho
inline constexpr units::Dimension kEnergyPerDensity{5, -1, -2, 0};         // (de/drho)_T
}  // namespace dim

namespace host {
inline constexpr Factor kDensity = host_factor(units::kDensity);                  // g/cm3
inline constexpr Factor kPressure = host_factor(units::kPressure);                // dyn/cm2
inline constexpr Factor kTemperature = host_factor(units::kTemperature);          // eV
inline constexpr Factor kVelocity = host_factor(units::kVelocity);                // cm/s
inline constexpr Factor kSpecificEnergy = host_factor(units::kSpecificEnergy);    // erg/g
inline constexpr Factor kSpecificEntropy = host_factor(units::kSpecificEntropy);  // erg/(g eV)
inline constexpr Factor kTime = host_factor(units::kTime);                        // s
inline constexpr Factor kStrainRate = host_factor(units::kStrainRate);            // 1/s
inline constexpr Factor kSpecificStrain = host_factor(units::kSpecificStrain);    // cm3/g
inline constexpr Factor kPressurePerTemperature = host_factor(dim::kPressurePerTemperature);
inline constexpr Factor kEnergyPerDensity = host_factor(dim::kEnergyPerDensity);
}  // namespace host

// Density and specific strain have the same unit in both systems: no conversion is applied to
// them (and none is needed, the factors are exactly 1).
static_assert(host::kDensity.to_host == 1.0 && host::kDensity.to_model == 1.0);
static_assert(host::kSpecificStrain.to_host == 1.0 && host::kSpecificStrain.to_model == 1.0);

}  // namespace ver::isv
