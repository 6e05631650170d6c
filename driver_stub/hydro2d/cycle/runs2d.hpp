// Blocks of cells of one material along rows (docs/host2d.md section 3): the maximal runs of
// consecutive present cells that do not cross the end of a row, so a block handed to a
// material (and later to the VER hooks) is contiguous along a row.
#pragma once

#include <vector>

#include "driver_stub/hydro/cycle/runs.hpp"

namespace ver::hydro2d {

/// The runs of cells c with vol[c] > 0, split at every row end (c = j nr + i), into `runs`
/// (cleared first; no allocation once its capacity suffices).
inline void find_row_runs(const std::vector<double>& vol, int nr, std::vector<hydro::Run>& runs) {
  runs.clear();
  const int n = static_cast<int>(vol.size());
  for (int row = 0; row < n; row += nr) {
    const int end = row + nr;
    int c = row;
    while (c < end) {
      while (c < end && !(vol[c] > 0.0)) ++c;
      const int first = c;
      while (c < end && vol[c] > 0.0) ++c;
      if (c > first) runs.push_back(hydro::Run{first, c - first});
    }
  }
}

}  // namespace ver::hydro2d
