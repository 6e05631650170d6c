// Thermodynamics on blocks: the EOS of each material in energy form, and the end-of-cycle
// sequence of docs/model.md section 3 (for VER: VERSWP -> EOSVEV -> VERSTO; host materials: their
// EOS).
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Outputs of eos_energy, one value per cell at the same offsets as the inputs.
struct EosOut {
  double *p, *T, *cs, *dpde;
};

/// The EOS of material k in energy form on cells [first, first + n) at the Lagrangian step's
/// trial state: rho, e given. A VER material reads its EOS extra variables (call swap_runs
/// first) and also writes S, ist, nit of its scratch. Returns the failure, if any (cell index in
/// the mesh numbering).
CycleFailure eos_energy(Hydro& h, int k, int first, int n, const double* rho, const double* e,
                        const EosOut& out);

/// The material's preparation on its runs (VER: VERSWP; no-op for host materials).
CycleFailure swap_runs(Hydro& h, int k);

/// End of the cycle on the current (Lagrangian or remapped) state: for every material and
/// run, VER: VERSWP, EOSVEV, VERSTO; host materials: EOS; then p, T, cs and (host materials)
/// usm of the fields. The runs are recomputed from the volumes first.
CycleFailure finish_thermo(Hydro& h);

}  // namespace ver::hydro
