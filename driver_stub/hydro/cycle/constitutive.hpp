// The constitutive update of a cycle, per material on its blocks of cells: VER through VERDRV
// (the hook gets rho at n+1, p at n, the half-step D and the extra variables at n), copper
// through Steinberg-Guinan, no strength otherwise. Leaves the deviators at n in scratch s_old.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

CycleFailure update_strength(Hydro& h, double dt);

}  // namespace ver::hydro
