// The state of a 2D run: the fixed rectilinear mesh, the node positions and velocities (moved
// by the Lagrangian step; back on the fixed mesh after an Eulerian remap) and, for every
// material, the 1D host's dense per-cell arrays (hydro::MaterialField: volume, mass, density,
// energy, pressure, temperature, sound speed, 6 deviator components, extra variables), zero
// where the material is absent. The void is the unfilled part of a cell, as in 1D.
//
// The contract between the Lagrangian step and the remap: after the step, nodes (r, z) are at
// their Lagrangian positions, every material's `vol` is its share of the moved cell (the
// quadrilateral of the cell's four nodes, volume by rz_geometry.hpp) and mass, e, s and xv are
// the Lagrangian values. The remap returns the state to `mesh`: the volume crossing each fixed
// face is the signed volume the face sweeps between its fixed and its moved position, so the
// moved cell's volume is the fixed one plus the sum of its four faces' swept volumes, exactly.
#pragma once

#include <vector>

#include "driver_stub/hydro/cycle/state.hpp"
#include "driver_stub/hydro2d/mesh/rz_mesh.hpp"

namespace ver::hydro2d {

struct State2d {
  double t = 0.0;
  long cycle = 0;
  double dt_prev = 0.0;   // the last step (0 before cycle 1)
  RzMesh mesh;            // the fixed (Eulerian) grid; cells c = j nr + i, nodes n = j (nr+1) + i
  std::vector<double> r;  // node positions, mesh.nodes() each, cm
  std::vector<double> z;
  std::vector<double> ur;  // node velocities at t (the step is a predictor-corrector), cm/s
  std::vector<double> uz;
  std::vector<double> q;  // edge viscosity of the last step, largest edge per cell, dyn/cm2
  std::vector<hydro::MaterialField> mats;
  hydro::Balance balance;  // the 1D host's running sums (per unit area there, cm3-based here)
  hydro::Counters counters;
  double initial_mass = 0.0, initial_energy = 0.0;
};

}  // namespace ver::hydro2d
