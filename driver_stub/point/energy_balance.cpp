#include "driver_stub/point/energy_balance.hpp"

#include <algorithm>
#include <cmath>

namespace ver::point {

void EnergyBalance::add(const BalanceRow& row) {
  if (rows_ == 0) {
    e_first_ = row.e;
  } else {
    double w0 = 0.0, w1 = 0.0;  // sigma : D / rho at both ends, with the step's D
    for (int i = 0; i < 3; ++i) {
      w0 += previous_.sigma[i] * row.D[i];
      w1 += row.sigma[i] * row.D[i];
    }
    w0 /= previous_.rho;
    w1 /= row.rho;
    work_ += 0.5 * row.dt * (w0 + w1);
    gross_ += 0.5 * row.dt * (std::abs(w0) + std::abs(w1));
  }
  e_last_ = row.e;
  previous_ = row;
  ++rows_;
}

double EnergyBalance::relative_error() const {
  const double scale = std::max(std::abs(delta_e()), gross_);
  return scale > 0.0 ? std::abs(delta_e() - work_) / scale : 0.0;
}

}  // namespace ver::point
