// One extra (per-cell, per-material) variable as a model registers it (MIG: name, plot key,
// advection flag IADVCT, type ITYPE, initial value).
#pragma once

#include <string>

namespace ver::hydro {

enum class Advect { kMass = 0, kVolume = 1, kNone = 2 };

struct ExtraVariable {
  std::string name;  // descriptive
  std::string key;   // plot key, the column name in the output
  Advect advect = Advect::kMass;
  int type = 1;  // ITYPE (1 scalar, 5 / -5 deviator components)
  double init = 0.0;
};

}  // namespace ver::hydro
