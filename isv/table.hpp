// THE table of the model's extra variables (ISVs): every other description of them is derived
// from it. At build time the generator abi/gen/ver_abi_gen.cpp writes from it the C++ views
// over a host column (eos::MixtureIsv, CeIsv, their load and store code and the UINISV/EOSVEK
// metadata: generated/isv/views.hpp), and the VER_CE_* / VER_EOS_* constants of the C header
// and of the Fortran module (generated/abi/ver_abi.h, ver_abi.f90). docs/abi.md section 10
// describes the table and the generator.
//
// Rows in column order. A row of group kEos is in both groups: the EOS group SVE(1:13) is the
// first 13 rows of the CE group SV(1:15) under its own keys; kCe rows are in the CE group only.
// A deviator row is 5 consecutive values in the order 11, 22, 12, 23, 31 (33 = -(11 + 22)):
// its keys and names get the component appended (E11, "strain deviator e11").
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "common/units.hpp"

namespace ver::isv {

enum class Group { kEos, kCe };
/// IADVCT codes of the MIG extra-variable request.
enum class Advection : int { kMass = 0, kVolume = 1, kNone = 2 };
/// kScalar: one value (ITYPE 1); kDeviator5: five values (ITYPE 5, then -5 four times).
enum class Type { kScalar, kDeviator5 };
/// Initial value (both phases at their reference densities, chi = S = 0).
enum class Initial { kZero, kGasMassFraction, kGasVolumeFraction, kDensity };

/// ITYPE codes: MIG's scalar, and this library's 5-component deviator (11, 22, 12, 23, 31):
/// 5 on its first component, -5 on the four following ones.
inline constexpr int kTypeScalar = 1;
inline constexpr int kTypeDeviatorFirst = 5;
inline constexpr int kTypeDeviatorNext = -5;

struct Row {
  std::string_view field;    // member of the C++ view (model units)
  std::string_view ce_key;   // plot key in the CE group (KEYA of UINISV)
  std::string_view eos_key;  // plot key in the EOS group (KEYA of EOSVEK); "" for kCe rows
  std::string_view name;     // NAMEA text (the EOS group's is prefixed "EOS ")
  Group group;
  std::size_t offset;  // 1-based row of the first value in the host's column
  std::size_t width;   // number of values: 1 or 5
  units::Dimension dimension;
  Advection advection;
  Type type;
  Initial initial;
  std::string_view meaning;  // for the generated header's table
};

namespace table {
using units::kDensity, units::kDimensionless, units::kSpecificEntropy, units::kSpecificStrain;
// clang-format off
inline constexpr std::array<Row, 7> kRows{{
  // field     CE key  EOS key name                        group       off wid dimension         advection          type              initial
  {"e",       "E",    "ER",   "strain deviator e",        Group::kEos,  1, 5, kSpecificStrain,  Advection::kMass,   Type::kDeviator5, Initial::kZero,              "specific strain deviator e_ij"},
  {"c",       "CMS",  "CRMS", "gas mass concentration",   Group::kEos,  6, 1, kDimensionless,   Advection::kMass,   Type::kScalar,    Initial::kGasMassFraction,   "gas mass concentration c"},
  {"theta",   "TET",  "RTET", "gas volume concentration", Group::kEos,  7, 1, kDimensionless,   Advection::kVolume, Type::kScalar,    Initial::kGasVolumeFraction, "gas volume concentration theta"},
  {"chi",     "XI",   "XIR",  "entropy disequilibrium",   Group::kEos,  8, 1, kSpecificEntropy, Advection::kMass,   Type::kScalar,    Initial::kZero,              "entropy disequilibrium chi"},
  {"lambda",  "LM",   "LMR",  "strain imbalance lambda",  Group::kEos,  9, 5, kSpecificStrain,  Advection::kMass,   Type::kDeviator5, Initial::kZero,              "strain imbalance lambda_ij"},
  {"rho_old", "RHOO", "",     "density at cycle start",   Group::kCe,  14, 1, kDensity,         Advection::kNone,   Type::kScalar,    Initial::kDensity,           "density at the start of the cycle"},
  {"S_old",   "ENT",  "",     "entropy at cycle start",   Group::kCe,  15, 1, kSpecificEntropy, Advection::kNone,   Type::kScalar,    Initial::kZero,              "mixture entropy S at the start of the cycle"},
}};
// clang-format on
}  // namespace table

/// Component suffixes of a deviator row, in column order.
inline constexpr std::array<std::string_view, 5> kDeviatorSuffix{"11", "22", "12", "23", "31"};

constexpr std::size_t count(Group g) {
  std::size_t n = 0;
  for (const Row& r : table::kRows)
    if (g == Group::kCe || r.group == Group::kEos) n += r.width;
  return n;
}

/// The rows are contiguous from 1, each width matches its type, and the EOS rows come first.
constexpr bool consistent() {
  std::size_t next = 1;
  bool ce_seen = false;
  for (const Row& r : table::kRows) {
    if (r.offset != next || r.width != (r.type == Type::kDeviator5 ? 5u : 1u)) return false;
    if (r.group == Group::kEos && ce_seen) return false;
    if (r.group == Group::kEos && r.eos_key.empty()) return false;
    ce_seen = ce_seen || r.group == Group::kCe;
    next += r.width;
  }
  return true;
}
static_assert(consistent(), "isv/table.hpp: offsets, widths or group order are inconsistent");

inline constexpr std::size_t kCeCount = count(Group::kCe);
inline constexpr std::size_t kEosCount = count(Group::kEos);
inline constexpr std::size_t kRdimRows = 7;  // length, mass, time, temperature, count,
                                             // current, luminosity

/// One extra variable as a host registers it (one value of a row: a deviator gives five).
struct Variable {
  std::string_view key;   // plot key (KEYA)
  std::string_view name;  // descriptive name (NAMEA)
  units::Dimension dimension;
  Advection advection;
  int type;  // ITYPE
  Initial initial;
};

}  // namespace ver::isv
