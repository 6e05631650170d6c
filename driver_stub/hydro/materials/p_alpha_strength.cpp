#include "driver_stub/hydro/materials/p_alpha_strength.hpp"

#include <cmath>

namespace ver::hydro {

void PAlphaStrength::shear_block(int n, const double* phi, int ld, double* shear) const {
  for (int i = 0; i < n; ++i) shear[i] = g0_ * phi[static_cast<long>(ld) * i];
}

void PAlphaStrength::update_block(int n, double dt, const double* phi, int ld, const double* d,
                                  double* s, double* shear) const {
  for (int i = 0; i < n; ++i) {
    double* si = s + 6 * i;
    const double* di = d + 6 * i;
    const double f = phi[static_cast<long>(ld) * i];
    const double g = g0_ * f;
    const double y = y0_ * f;
    const double tr = (di[0] + di[1] + di[2]) / 3.0;
    for (int j = 0; j < 3; ++j) si[j] += 2.0 * g * dt * (di[j] - tr);
    for (int j = 3; j < 6; ++j) si[j] += 2.0 * g * dt * di[j];
    const double ss = si[0] * si[0] + si[1] * si[1] + si[2] * si[2] +
                      2.0 * (si[3] * si[3] + si[4] * si[4] + si[5] * si[5]);
    const double eq = std::sqrt(1.5 * ss);
    if (eq > y) {
      const double scale = eq > 0.0 ? y / eq : 0.0;
      for (int j = 0; j < 6; ++j) si[j] *= scale;
    }
    shear[i] = g;
  }
}

}  // namespace ver::hydro
