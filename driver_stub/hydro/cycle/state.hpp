// The state of a run: a 1D mesh of cells with node positions and node velocities, and for every
// material dense per-cell arrays (zero where the material is absent). Thermodynamics is
// cell-centred, per material; the void is the unfilled part of a cell. This layout (nodes,
// cells, per-material cell arrays, extra-variable columns) is the one a 2D axisymmetric version
// keeps, with more node coordinates and face areas.
#pragma once

#include <vector>

namespace ver::hydro {

inline constexpr int kMaxMaterials = 16;

/// One material on every cell.
struct MaterialField {
  std::vector<double> vol;   // material volume per cell, cm3 (per cm2 of area in 1D)
  std::vector<double> mass;  // g
  std::vector<double> rho;   // mass / vol, g/cm3 (0 where absent)
  std::vector<double> e;     // specific internal energy, erg/g
  std::vector<double> p;     // pressure, dyn/cm2
  std::vector<double> T;     // temperature, eV
  std::vector<double> cs;    // sound speed of the EOS, cm/s
  std::vector<double> usm;   // uniaxial-strain modulus rho c_L^2, dyn/cm2
  std::vector<double> s;     // stress deviator, 6 per cell (11, 22, 33, 12, 23, 31), dyn/cm2
  std::vector<double> xv;    // extra variables, nxv per cell
  int nxv = 0;
  void resize(int cells, int n_extra);
  bool present(int j) const { return vol[j] > 0.0; }
};

/// Running sums for the mass and energy balance (boundary fluxes, removals, work).
struct Balance {
  double mass_in = 0.0, mass_out = 0.0, mass_removed = 0.0;
  double energy_in = 0.0, energy_out = 0.0, energy_removed = 0.0;  // internal + kinetic
  double boundary_work = 0.0;  // work of the boundary tractions on the mesh, erg/cm2
  // Eulerian: the kinetic energy the momentum remap removed, and the part of it given back to
  // the internal energy (`debar on`; not a balance term: kinetic turned into internal energy)
  double remap_ke_loss = 0.0, remap_ke_returned = 0.0;
  double remap_centring = 0.0;         // centre_remap_energy's heat (remap_energy.hpp)
  double remap_lagrangian_work = 0.0;  // complete_lagrangian_work's heat (remap_energy.hpp)
};

/// Counters for the summary.
struct Counters {
  long retries = 0;            // cycles repeated with a smaller step
  long hook_calls = 0;         // VER block calls
  long hook_cells = 0;         // cells passed to them
  long newton_iterations = 0;  // EOS entropy solves + VERDRV's three solves
  long newton_max = 0;
  double theta_min = 1.0, theta_max = 0.0;  // over every VER cell and cycle
  double dt_min = 0.0, dt_max = 0.0;
};

/// Tracer particles: positions and the recorded history (t, x and the cell's values).
struct Tracers {
  std::vector<double> x;
  std::vector<std::vector<double>> history;  // per tracer: rows of record_width values
  double next_record = 0.0;
};

struct State {
  double t = 0.0;
  long cycle = 0;
  double dt_prev = 0.0;  // the step that produced the node velocities u (0 before cycle 1)
  int cells = 0;
  std::vector<double> x;        // node positions, cells + 1
  std::vector<double> x_fixed;  // the Eulerian grid
  std::vector<double> u;        // node velocities at the half step t - dt_prev / 2, cm/s
  std::vector<double> q;        // artificial viscosity of the last half step, per cell
  std::vector<MaterialField> mats;
  Balance balance;
  Counters counters;
  double initial_mass = 0.0, initial_energy = 0.0;
};

/// The mass of cell j, all materials.
inline double cell_mass(const State& s, int j) {
  double m = 0.0;
  for (const auto& f : s.mats) m += f.mass[j];
  return m;
}

}  // namespace ver::hydro
