// The energy balance of a run, from the written columns only (t, dt, rho, e, sigma_ii, D_ii):
// e(t) - e(0) against the trapezoidal integral of sigma : D / rho dt, with the step's D (constant
// over the step, the D columns of the row that ends it). The relative error is measured against
// the gross work, the integral of |sigma : D| / rho dt, so that unloading paths (net work near
// zero) are judged on the work actually done.
#pragma once

#include <array>

namespace ver::point {

struct BalanceRow {
  double dt = 0.0;                // s (0 for the first row)
  double rho = 0.0;               // g/cm3
  double e = 0.0;                 // kJ/g
  std::array<double, 3> sigma{};  // GPa
  std::array<double, 3> D{};      // 1/s, the step ending at this row
};

class EnergyBalance {
 public:
  void add(const BalanceRow& row);

  double delta_e() const { return e_last_ - e_first_; }  // kJ/g
  double work() const { return work_; }                  // kJ/g
  double gross_work() const { return gross_; }           // kJ/g
  /// |delta_e - work| / max(|delta_e|, gross work); 0 when nothing happened.
  double relative_error() const;
  long rows() const { return rows_; }

 private:
  long rows_ = 0;
  double e_first_ = 0.0, e_last_ = 0.0;
  double work_ = 0.0, gross_ = 0.0;
  BalanceRow previous_;
};

}  // namespace ver::point
