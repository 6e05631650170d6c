#include "driver_stub/hydro/cycle/volume_share.hpp"

#include <algorithm>

namespace ver::hydro {

void share_volume(int nm, double v_old, double v_new, double* vm, const double* p,
                  const double* K) {
  double filled = 0.0;
  int count = 0, only = -1;
  for (int k = 0; k < nm; ++k)
    if (vm[k] > 0.0) {
      filled += vm[k];
      ++count;
      only = k;
    }
  if (count == 0) return;
  const double void_old = std::max(v_old - filled, 0.0);
  const bool has_void = void_old > 1e-12 * v_old;
  if (count == 1 && !has_void) {
    vm[only] = v_new;
    return;
  }
  const double dv = v_new - v_old;
  double to_materials = dv;
  if (has_void) {
    if (dv < 0.0) {
      to_materials = dv + std::min(-dv, void_old);  // the void closes first
    } else {
      double room = 0.0;  // expansion that brings the materials to zero pressure
      for (int k = 0; k < nm; ++k)
        if (vm[k] > 0.0 && p[k] > 0.0 && K[k] > 0.0) room += vm[k] * p[k] / K[k];
      to_materials = std::min(dv, room);
    }
  }
  double wsum = 0.0;
  for (int k = 0; k < nm; ++k)
    if (vm[k] > 0.0) wsum += vm[k] / std::max(K[k], 1e-300);
  for (int k = 0; k < nm; ++k)
    if (vm[k] > 0.0) vm[k] += to_materials * (vm[k] / std::max(K[k], 1e-300)) / wsum;
}

}  // namespace ver::hydro
