// The extra variables (ISVs) of the VER model as a host registers them (SPEC section 4):
// for each one its plot key, name, dimension (RDIM), advection flag (IADVCT) and type
// (ITYPE). The CE group (15 values, UINISV) and the EOS group (13 values, EOSVEK) share the
// order of their first 13 entries. Values are in host units when they cross the ABI.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "common/units.hpp"

namespace ver::isv {

/// IADVCT codes of the MIG extra-variable request.
enum class Advection : int { kMass = 0, kVolume = 1, kNone = 2 };

/// ITYPE codes: MIG's scalar, and this library's 5-component deviator (11, 22, 12, 23, 31):
/// 5 on its first component, -5 on the four following ones.
inline constexpr int kTypeScalar = 1;
inline constexpr int kTypeDeviatorFirst = 5;
inline constexpr int kTypeDeviatorNext = -5;

struct Variable {
  std::string_view key;   // plot key (KEYA)
  std::string_view name;  // descriptive name (NAMEA)
  units::Dimension dimension;
  Advection advection;
  int type;
};

inline constexpr std::size_t kCeCount = 15;
inline constexpr std::size_t kEosCount = 13;
inline constexpr std::size_t kRdimRows = 7;  // length, mass, time, temperature, count,
                                             // current, luminosity

/// 0-based positions inside one cell's column (the ABI's 1-based VER_CE_* minus 1).
namespace ce {
inline constexpr std::size_t kE = 0;  // 5 values
inline constexpr std::size_t kC = 5;
inline constexpr std::size_t kTheta = 6;
inline constexpr std::size_t kChi = 7;
inline constexpr std::size_t kLambda = 8;  // 5 values
inline constexpr std::size_t kRhoOld = 13;
inline constexpr std::size_t kSOld = 14;
}  // namespace ce

const std::array<Variable, kCeCount>& ce_variables();
const std::array<Variable, kEosCount>& eos_variables();

/// Keys or names joined by '|'.
std::string joined_keys(std::span<const Variable> vars);
std::string joined_names(std::span<const Variable> vars);

/// RDIM column of one variable: the four exponents of its dimension, then three zeros.
std::array<double, kRdimRows> rdim(const Variable& v);

/// Initial values in host units (SPEC section 4): both phases at their reference densities.
std::array<double, kCeCount> ce_initial(double rho0, double c, double theta);
std::array<double, kEosCount> eos_initial(double c, double theta);

}  // namespace ver::isv
