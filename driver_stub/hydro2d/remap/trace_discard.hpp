// The discard of trace materials by their mass fraction (docs/host2d.md, "A trace by its mass
// fraction"; CTH's rule of small mass fractions in mixed cells): at the end of the remap's last
// sweep a material whose mass in a cell is below mf_min of the cell's mass is taken out of the
// cell, and its volume, mass and internal energy go to the cell's other materials: the volume
// in proportion to their volumes (every one's density changes by the same factor), or to the
// cell's void when it holds void (their densities do not change: a porous solid given the
// volume of a rarefied gas trace at its mass is below its cold curve, the EOS fails and the
// step is cut without end, docs/buried_charge.md "The Run3 stall"), the mass and the energy
// in proportion to their masses (every one's specific energy changes by the same amount). The
// cell's mass does not change, so the node masses, the momentum and the kinetic energy do not
// either; the internal energy is conserved to round-off.
#pragma once

#include <vector>

#include "driver_stub/hydro/materials/material.hpp"
#include "driver_stub/hydro2d/cycle/state2d.hpp"

namespace ver::hydro2d {

/// What the discards of a remap moved: material-cell pairs taken out, and their mass (g) and
/// internal energy (erg), now the other materials' of the same cells.
struct DiscardSums {
  long count = 0;
  double mass = 0.0, energy = 0.0;
};

/// True when a material of mass `mass` in a cell of mass `cell_mass` is a trace to discard
/// (mf_min = 0: never).
inline bool is_trace(double mass, double cell_mass, double mf_min) {
  return mass < mf_min * cell_mass;
}

/// Discards the traces of cell c (the materials' fields after the sweep's write-back), adding
/// to `sums`. A cell whose materials are all traces keeps them (not possible for mf_min <= 1e-3
/// with fewer than 1000 materials; there is nobody to give them to).
void discard_traces(State2d& s, const std::vector<hydro::Material>& materials, int c, double mf_min,
                    DiscardSums& sums);

}  // namespace ver::hydro2d
