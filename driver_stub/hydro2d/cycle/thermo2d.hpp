// The 2D host's materials' thermodynamics on blocks along rows: the EOS in energy form. For now
// every material is the 1D host's ideal gas; this is the one file that calls it (the host's
// materials move behind an interface, and only thermo2d.cpp changes then).
#pragma once

#include <vector>

#include "driver_stub/hydro/cycle/runs.hpp"
#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

/// Outputs of eos_runs, one value per cell (dense arrays over the mesh's cells).
struct Eos2dOut {
  double *p, *T, *cs, *dpde;
};

/// The EOS of material k at (rho, e) on the given runs that start in cells [first, end).
/// Returns the first failing cell.
Failure2d eos_runs(const Host2d& h, int k, const std::vector<hydro::Run>& runs, int first, int end,
                   const double* rho, const double* e, const Eos2dOut& out);

/// The specific energy of material k at density rho and pressure p, erg/g.
double energy_at_pressure(const Gas2d& gas, double rho, double p);

/// End of the cycle: p, T, cs and usm = rho c^2 of every material at its (rho, e); the runs
/// are recomputed from the volumes first. Threads over blocks of rows (rows2d.hpp).
Failure2d finish_thermo2d(Host2d& h);

}  // namespace ver::hydro2d
