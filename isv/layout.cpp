#include "isv/layout.hpp"

#include "abi/ver_abi.h"

namespace ver::isv {
namespace {

constexpr units::Dimension kNone = units::kDimensionless;
constexpr units::Dimension kStrain = units::kSpecificStrain;
constexpr units::Dimension kEntropy = units::kSpecificEntropy;
constexpr Advection kMass = Advection::kMass;
constexpr int kS = kTypeScalar;
constexpr int kD1 = kTypeDeviatorFirst;
constexpr int kDn = kTypeDeviatorNext;

// clang-format off
constexpr std::array<Variable, kCeCount> kCe{{
    {"E11", "strain deviator e11", kStrain, kMass, kD1},
    {"E22", "strain deviator e22", kStrain, kMass, kDn},
    {"E12", "strain deviator e12", kStrain, kMass, kDn},
    {"E23", "strain deviator e23", kStrain, kMass, kDn},
    {"E31", "strain deviator e31", kStrain, kMass, kDn},
    {"CMS", "gas mass concentration", kNone, kMass, kS},
    {"TET", "gas volume concentration", kNone, Advection::kVolume, kS},
    {"XI", "entropy disequilibrium", kEntropy, kMass, kS},
    {"LM11", "strain imbalance lambda11", kStrain, kMass, kD1},
    {"LM22", "strain imbalance lambda22", kStrain, kMass, kDn},
    {"LM12", "strain imbalance lambda12", kStrain, kMass, kDn},
    {"LM23", "strain imbalance lambda23", kStrain, kMass, kDn},
    {"LM31", "strain imbalance lambda31", kStrain, kMass, kDn},
    {"RHOO", "density at cycle start", units::kDensity, Advection::kNone, kS},
    {"ENT", "entropy at cycle start", kEntropy, Advection::kNone, kS},
}};

constexpr std::array<Variable, kEosCount> kEos{{
    {"ER11", "EOS strain deviator e11", kStrain, kMass, kD1},
    {"ER22", "EOS strain deviator e22", kStrain, kMass, kDn},
    {"ER12", "EOS strain deviator e12", kStrain, kMass, kDn},
    {"ER23", "EOS strain deviator e23", kStrain, kMass, kDn},
    {"ER31", "EOS strain deviator e31", kStrain, kMass, kDn},
    {"CRMS", "EOS gas mass concentration", kNone, kMass, kS},
    {"RTET", "EOS gas volume concentration", kNone, Advection::kVolume, kS},
    {"XIR", "EOS entropy disequilibrium", kEntropy, kMass, kS},
    {"LMR11", "EOS strain imbalance lambda11", kStrain, kMass, kD1},
    {"LMR22", "EOS strain imbalance lambda22", kStrain, kMass, kDn},
    {"LMR12", "EOS strain imbalance lambda12", kStrain, kMass, kDn},
    {"LMR23", "EOS strain imbalance lambda23", kStrain, kMass, kDn},
    {"LMR31", "EOS strain imbalance lambda31", kStrain, kMass, kDn},
}};
// clang-format on

// The public header's layout and this table must agree.
static_assert(VER_NX_CE == kCeCount && VER_NX_EOS == kEosCount && VER_NRDIM == kRdimRows);
static_assert(VER_CE_E11 - 1 == ce::kE && VER_CE_CMS - 1 == ce::kC &&
              VER_CE_TET - 1 == ce::kTheta && VER_CE_XI - 1 == ce::kChi &&
              VER_CE_LM11 - 1 == ce::kLambda && VER_CE_RHOO - 1 == ce::kRhoOld &&
              VER_CE_ENT - 1 == ce::kSOld);
constexpr int num(int x) {
  return x;
}
static_assert(num(VER_EOS_CRMS) == num(VER_CE_CMS) && num(VER_EOS_RTET) == num(VER_CE_TET) &&
              num(VER_EOS_XIR) == num(VER_CE_XI) && num(VER_EOS_LMR11) == num(VER_CE_LM11));
static_assert(VER_ADVECT_MASS == static_cast<int>(Advection::kMass) &&
              VER_ADVECT_VOLUME == static_cast<int>(Advection::kVolume) &&
              VER_ADVECT_NONE == static_cast<int>(Advection::kNone));
static_assert(VER_ITYPE_SCALAR == kTypeScalar && VER_ITYPE_DEV5_FIRST == kTypeDeviatorFirst &&
              VER_ITYPE_DEV5_NEXT == kTypeDeviatorNext);

template <class Field>
std::string join(std::span<const Variable> vars, Field field) {
  std::string out;
  for (const Variable& v : vars) {
    if (!out.empty()) out += '|';
    out += field(v);
  }
  return out;
}

}  // namespace

const std::array<Variable, kCeCount>& ce_variables() {
  return kCe;
}
const std::array<Variable, kEosCount>& eos_variables() {
  return kEos;
}

std::string joined_keys(std::span<const Variable> vars) {
  return join(vars, [](const Variable& v) { return v.key; });
}
std::string joined_names(std::span<const Variable> vars) {
  return join(vars, [](const Variable& v) { return v.name; });
}

std::array<double, kRdimRows> rdim(const Variable& v) {
  return {static_cast<double>(v.dimension.length),
          static_cast<double>(v.dimension.mass),
          static_cast<double>(v.dimension.time),
          static_cast<double>(v.dimension.temperature),
          0.0,
          0.0,
          0.0};
}

std::array<double, kCeCount> ce_initial(double rho0, double c, double theta) {
  std::array<double, kCeCount> v{};
  v[ce::kC] = c;
  v[ce::kTheta] = theta;
  v[ce::kRhoOld] = rho0;
  return v;
}

std::array<double, kEosCount> eos_initial(double c, double theta) {
  std::array<double, kEosCount> v{};
  v[ce::kC] = c;
  v[ce::kTheta] = theta;
  return v;
}

}  // namespace ver::isv
