// The 27 VP_data keys of the VER model (report 4.1.3, docs/model.md section 6), in UI order.
// Values are stored exactly as read, in model input units (cm, g, 10 us, K).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "common/units.hpp"

namespace ver {

// clang-format off
enum class Key : std::size_t {
  RHO, C0G, GAMG, RHOS, C0S, B0S, ALF, BET, GAMS, CVS, PRS0, LGEP1, LGEP2, Y1C, Y2C,
  Y1T, Y2T, AN2, AM2, TET00, PCR, ANCR, PSI00, D0, AKG, AKS, AHTS,
};
// clang-format on
inline constexpr std::size_t kKeyCount = 27;

/// How a key's value is bounded on its own (cross-key rules live in the validator).
enum class Bound {
  kPositive,      // (0, inf)
  kNonNegative,   // [0, inf)
  kAboveOne,      // (1, inf)
  kUnitInterval,  // [0, 1)
  kFinite,        // any finite number
  kTensileYield,  // < 0 means "same as compression", otherwise (0, inf)
};

struct KeyInfo {
  Key key;
  std::string_view name;
  std::string_view alias;  // spelling printed in the report's key list ("" = none)
  units::Dimension dimension;
  Bound bound;
  std::string_view meaning;
  std::string_view unit;  // model input unit, for messages and docs
};

// clang-format off
inline constexpr std::array<KeyInfo, kKeyCount> kKeys{{
    {Key::RHO, "RHO", "", units::kDensity, Bound::kPositive, "initial density of the porous material rho0", "g/cm3"},
    {Key::C0G, "C0G", "COG", units::kVelocity, Bound::kPositive, "sound velocity of the gas c0 (eq. 14)", "km/s"},
    {Key::GAMG, "GAMG", "", units::kDimensionless, Bound::kAboveOne, "polytropic exponent of the gas (eq. 14)", "1"},
    {Key::RHOS, "RHOS", "", units::kDensity, Bound::kPositive, "reference density of the solid rho0s (eq. 11)", "g/cm3"},
    {Key::C0S, "C0S", "COS", units::kVelocity, Bound::kPositive, "bulk sound velocity of the solid a0 (eq. 11)", "km/s"},
    {Key::B0S, "B0S", "BOS", units::kVelocity, Bound::kPositive, "shear sound velocity of the solid b0 (eq. 11)", "km/s"},
    {Key::ALF, "ALF", "", units::kDimensionless, Bound::kPositive, "bulk modulus exponent alpha0 (eq. 11)", "1"},
    {Key::BET, "BET", "", units::kDimensionless, Bound::kFinite, "shear modulus exponent beta0 (eq. 11)", "1"},
    {Key::GAMS, "GAMS", "", units::kDimensionless, Bound::kNonNegative, "Grueneisen coefficient of the solid gamma0 (eq. 11)", "1"},
    {Key::CVS, "CVS", "", units::kSpecificEntropy, Bound::kPositive, "specific heat of the solid cvs (eq. 11)", "(km/s)^2/K"},
    {Key::PRS0, "PRS0", "", units::kPressure, Bound::kPositive, "ambient pressure p0", "GPa"},
    {Key::LGEP1, "LGEP1", "", units::kDimensionless, Bound::kFinite, "log10 of the first yield strain rate (1/s, eq. 17)", "log10(1/s)"},
    {Key::LGEP2, "LGEP2", "", units::kDimensionless, Bound::kFinite, "log10 of the second yield strain rate (1/s, eq. 17)", "log10(1/s)"},
    {Key::Y1C, "Y1C", "", units::kPressure, Bound::kPositive, "compressive yield at 10^LGEP1 1/s (eq. 17)", "GPa"},
    {Key::Y2C, "Y2C", "", units::kPressure, Bound::kPositive, "compressive yield at 10^LGEP2 1/s (eq. 17)", "GPa"},
    {Key::Y1T, "Y1T", "", units::kPressure, Bound::kTensileYield, "tensile yield at 10^LGEP1 1/s; < 0: same as compression", "GPa"},
    {Key::Y2T, "Y2T", "", units::kPressure, Bound::kTensileYield, "tensile yield at 10^LGEP2 1/s", "GPa"},
    {Key::AN2, "AN2", "", units::kDimensionless, Bound::kPositive, "initial defect density N0 (eq. 15)", "1"},
    {Key::AM2, "AM2", "", units::kDimensionless, Bound::kNonNegative, "defect multiplication factor M (eq. 15)", "1"},
    {Key::TET00, "TET00", "", units::kDimensionless, Bound::kUnitInterval, "starting volume concentration theta00 (eq. 23)", "1"},
    {Key::PCR, "PCR", "", units::kPressure, Bound::kPositive, "critical pressure of the compaction kinetic pc (eq. 23)", "GPa"},
    {Key::ANCR, "ANCR", "", units::kDimensionless, Bound::kPositive, "exponent of the compaction kinetic nc (eq. 23)", "1"},
    {Key::PSI00, "PSI00", "", units::kCompactionRate, Bound::kNonNegative, "compaction rate constant psi00 (eq. 23)", "(10 us)/cm^2"},
    {Key::D0, "D0", "", units::kLength, Bound::kPositive, "structure (grain) size d0 (eq. 18)", "cm"},
    {Key::AKG, "AKG", "", units::kConductivity, Bound::kPositive, "thermal conductivity of the gas k1 (eq. 18)", "g cm/(10us)^3/K"},
    {Key::AKS, "AKS", "", units::kConductivity, Bound::kPositive, "thermal conductivity of the solid k2 (eq. 18)", "g cm/(10us)^3/K"},
    {Key::AHTS, "AHTS", "", units::kDimensionless, Bound::kNonNegative, "heat exchange coefficient A_S (eq. 18)", "1"},
}};
// clang-format on

constexpr std::size_t index(Key k) {
  return static_cast<std::size_t>(k);
}
constexpr const KeyInfo& info(Key k) {
  return kKeys[index(k)];
}

/// The UI array: the 27 inputs of one material exactly as read (model input units).
struct VerInput {
  std::array<double, kKeyCount> ui{};
  constexpr double operator[](Key k) const { return ui[index(k)]; }
  constexpr double& operator[](Key k) { return ui[index(k)]; }
};

}  // namespace ver
