#include "driver_stub/hydro/materials/ideal_gas.hpp"

#include <cmath>

namespace ver::hydro {

int IdealGas::energy_block(int n, const double* rho, const double* e, double* p, double* T,
                           double* cs, double* dpde) const {
  int bad = -1;
  const double gm1 = k_.gamma - 1.0;
  for (int i = 0; i < n; ++i) {
    if (!(rho[i] > 0.0) || !(e[i] >= 0.0) || !std::isfinite(e[i]) || !std::isfinite(rho[i])) {
      if (bad < 0) bad = i;
      continue;
    }
    p[i] = gm1 * rho[i] * e[i];
    T[i] = e[i] / k_.cv;
    cs[i] = std::sqrt(k_.gamma * gm1 * e[i]);
    dpde[i] = gm1 * rho[i];
  }
  return bad;
}

}  // namespace ver::hydro
