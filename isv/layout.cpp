#include "isv/layout.hpp"

namespace ver::isv {
namespace {

template <class Field>
std::string join(std::span<const Variable> vars, Field field) {
  std::string out;
  for (const Variable& v : vars) {
    if (!out.empty()) out += '|';
    out += field(v);
  }
  return out;
}

template <std::size_t N>
std::array<double, N> initial(const std::array<Variable, N>& vars, double rho0, double c,
                              double theta) {
  std::array<double, N> out{};
  for (std::size_t j = 0; j < N; ++j) {
    switch (vars[j].initial) {
      case Initial::kZero:
        out[j] = 0.0;
        break;
      case Initial::kGasMassFraction:
        out[j] = c;
        break;
      case Initial::kGasVolumeFraction:
        out[j] = theta;
        break;
      case Initial::kDensity:
        out[j] = rho0;
        break;
    }
  }
  return out;
}

}  // namespace

const std::array<Variable, kCeCount>& ce_variables() {
  return kCeVariables;
}
const std::array<Variable, kEosCount>& eos_variables() {
  return kEosVariables;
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
  return initial(kCeVariables, rho0, c, theta);
}

std::array<double, kEosCount> eos_initial(double c, double theta) {
  return initial(kEosVariables, 0.0, c, theta);
}

}  // namespace ver::isv
