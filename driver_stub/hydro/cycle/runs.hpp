// Blocks of cells for the hook calls: the maximal runs of consecutive cells that contain a
// material (in 1D usually one run per material; in 2D runs along rows).
#pragma once

#include <vector>

namespace ver::hydro {

struct Run {
  int first = 0, count = 0;
};

/// The runs of cells j with vol[j] > 0 into `runs` (cleared first; no allocation once its
/// capacity suffices).
inline void find_runs(const std::vector<double>& vol, std::vector<Run>& runs) {
  runs.clear();
  const int n = static_cast<int>(vol.size());
  int j = 0;
  while (j < n) {
    while (j < n && !(vol[j] > 0.0)) ++j;
    const int first = j;
    while (j < n && vol[j] > 0.0) ++j;
    if (j > first) runs.push_back(Run{first, j - first});
  }
}

}  // namespace ver::hydro
