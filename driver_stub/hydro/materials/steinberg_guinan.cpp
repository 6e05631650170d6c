#include "driver_stub/hydro/materials/steinberg_guinan.hpp"

#include <algorithm>
#include <cmath>

namespace ver::hydro {

double SteinbergGuinan::factor(double rho, double p, double T) const {
  if (T >= k_.t_melt) return 0.0;
  return std::max(1.0 + k_.a * p / std::cbrt(rho / rho0_) - k_.b * (T - k_.t_ref), 0.0);
}

void SteinbergGuinan::shear_block(int n, const double* rho, const double* p, const double* T,
                                  double* shear) const {
  for (int i = 0; i < n; ++i) shear[i] = k_.g0 * factor(rho[i], p[i], T[i]);
}

void SteinbergGuinan::update_block(int n, double dt, const double* rho, const double* p,
                                   const double* T, const double* d, double* s, double* eps, int ld,
                                   double* shear) const {
  for (int i = 0; i < n; ++i) {
    double* si = s + 6 * i;
    const double* di = d + 6 * i;
    double& ep = eps[static_cast<long>(ld) * i];
    if (T[i] >= k_.t_melt) {  // melted: no shear stress
      for (int j = 0; j < 6; ++j) si[j] = 0.0;
      shear[i] = 0.0;
      continue;
    }
    const double f = factor(rho[i], p[i], T[i]);
    const double g = k_.g0 * f;
    const double hardening =
        std::min(k_.y0 * std::pow(1.0 + k_.beta * (ep + k_.eps_i), k_.n), k_.ymax);
    const double y = hardening * f;
    const double tr = (di[0] + di[1] + di[2]) / 3.0;
    for (int j = 0; j < 3; ++j) si[j] += 2.0 * g * dt * (di[j] - tr);
    for (int j = 3; j < 6; ++j) si[j] += 2.0 * g * dt * di[j];
    const double ss = si[0] * si[0] + si[1] * si[1] + si[2] * si[2] +
                      2.0 * (si[3] * si[3] + si[4] * si[4] + si[5] * si[5]);
    const double eq = std::sqrt(1.5 * ss);  // von Mises stress
    if (eq > y) {
      const double scale = eq > 0.0 ? y / eq : 0.0;
      for (int j = 0; j < 6; ++j) si[j] *= scale;
      if (g > 0.0) ep += (eq - y) / (3.0 * g);
    }
    shear[i] = g;
  }
}

}  // namespace ver::hydro
