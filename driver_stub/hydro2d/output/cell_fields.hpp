// The cell data the 2D host writes (docs/host2d.md section 5): per cell the volume fraction of
// every material (vf_<name>) and the void's (void_fraction, 1 - their sum), the mixture's density,
// pressure (volume-weighted), temperature and specific energy (mass-weighted), the velocity (the
// mean of the four nodes', 3 components with 0 for the third) and the viscosity q; per material
// rho_, p_, T_, e_<name>, its stress deviator s_<name> (4 components: rr, zz, tt, rz; when asked)
// and its extra variables by their keys (<key>_<name>). Built once per output, never in the cycle.
#pragma once

#include <string>
#include <vector>

#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

/// The void fraction of a cell whose materials fill `filled` of it: 1 - filled, at least 0 (a
/// round-off overfill is no negative void).
inline double void_fraction(double filled) {
  return filled < 1.0 ? 1.0 - filled : 0.0;
}

struct CellField {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components per cell, cells c = j nr + i
};

/// The fields of the state; `extra_keys[k]` names material k's extra variables (may be
/// shorter than the materials: no names, no extra variables written); the deviators s_<name>
/// only when `deviators` (ver run writes them).
std::vector<CellField> cell_fields(const Host2d& h,
                                   const std::vector<std::vector<std::string>>& extra_keys = {},
                                   bool deviators = false);

}  // namespace ver::hydro2d
