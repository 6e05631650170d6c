// Symmetric deviators stored as 5 numbers (11, 22, 12, 23, 31; 33 = -(11 + 22)), the order of
// the E and LM extra variables (docs/model.md section 4).
#pragma once

#include <array>

namespace ver::eos {

using Deviator5 = std::array<double, 5>;

/// Full contraction a_ij b_ij of two symmetric deviators.
inline double contract(const Deviator5& a, const Deviator5& b) {
  const double a33 = -(a[0] + a[1]);
  const double b33 = -(b[0] + b[1]);
  return a[0] * b[0] + a[1] * b[1] + a33 * b33 + 2.0 * (a[2] * b[2] + a[3] * b[3] + a[4] * b[4]);
}

}  // namespace ver::eos
