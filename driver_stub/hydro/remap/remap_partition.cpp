#include "driver_stub/hydro/remap/remap_partition.hpp"

#include <algorithm>

namespace ver::hydro {

namespace {

/// Volume fractions (materials 0..nm-1, void nm) of cell j, or of the exterior beyond it.
void fractions(const Hydro& h, int j, double* vf) {
  const int n = h.cells(), nm = h.nmat();
  const BoundarySide* side = j < 0 ? &h.left : j >= n ? &h.right : nullptr;
  if (side != nullptr) {
    for (int k = 0; k <= nm; ++k) vf[k] = 0.0;
    if (side->kind == BoundaryKind::kInflow) {
      vf[side->material] = 1.0;
      return;
    }
    if (side->kind == BoundaryKind::kFree) {
      vf[nm] = 1.0;
      return;
    }
    j = j < 0 ? 0 : n - 1;  // wall, transmissive: like the boundary cell
  }
  const State& s = h.state;
  const double v = s.x[j + 1] - s.x[j];
  double filled = 0.0;
  for (int k = 0; k < nm; ++k) {
    vf[k] = s.mats[k].vol[j] / v;
    filled += vf[k];
  }
  vf[nm] = std::max(1.0 - filled, 0.0);
}

}  // namespace

void partition_fluxes(Hydro& h) {
  const State& s = h.state;
  const int n = h.cells(), nm = h.nmat();
  for (auto& w : h.scratch) std::fill(w.face_vol.begin(), w.face_vol.end(), 0.0);
  double left[kMaxMaterials + 1], right[kMaxMaterials + 1], avail[kMaxMaterials + 1],
      key[kMaxMaterials + 1];
  int order[kMaxMaterials + 1];
  for (int j = 0; j < n; ++j) {
    const double out_right = std::max(h.delta[j + 1], 0.0);
    const double out_left = std::max(-h.delta[j], 0.0);
    if (out_right == 0.0 && out_left == 0.0) continue;
    fractions(h, j - 1, left);
    fractions(h, j + 1, right);
    double filled = 0.0;
    for (int k = 0; k < nm; ++k) {
      avail[k] = s.mats[k].vol[j];
      filled += avail[k];
    }
    avail[nm] = std::max(s.x[j + 1] - s.x[j] - filled, 0.0);
    int count = 0;
    for (int k = 0; k <= nm; ++k) {
      if (!(avail[k] > 0.0)) continue;
      key[k] = right[k] - left[k];
      int at = count++;
      while (at > 0 && key[order[at - 1]] > key[k]) {  // insertion sort, stable
        order[at] = order[at - 1];
        --at;
      }
      order[at] = k;
    }
    double rest = out_right;  // from the right end of the stack
    for (int a = count - 1; a >= 0 && rest > 0.0; --a) {
      const int k = order[a];
      const double take = std::min(rest, avail[k]);
      avail[k] -= take;
      rest -= take;
      if (k < nm) h.scratch[k].face_vol[j + 1] += take;
    }
    rest = out_left;  // from the left end
    for (int a = 0; a < count && rest > 0.0; ++a) {
      const int k = order[a];
      const double take = std::min(rest, avail[k]);
      avail[k] -= take;
      rest -= take;
      if (k < nm) h.scratch[k].face_vol[j] -= take;
    }
  }
  // exterior donors
  for (const bool at_left : {true, false}) {
    const int face = at_left ? 0 : n;
    const double in = at_left ? h.delta[0] : -h.delta[n];
    if (!(in > 0.0)) continue;
    double vf[kMaxMaterials + 1];
    fractions(h, at_left ? -1 : n, vf);
    for (int k = 0; k < nm; ++k)
      if (vf[k] > 0.0) h.scratch[k].face_vol[face] += (at_left ? 1.0 : -1.0) * in * vf[k];
  }
}

}  // namespace ver::hydro
