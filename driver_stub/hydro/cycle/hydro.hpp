// The mock host's core: deck, materials, state, boundary data and the per-cycle work arrays,
// allocated once. The cycle's parts are free functions in their own files (timestep, kick,
// lagrange, constitutive, energy, thermo, remap).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "driver_stub/hydro/cycle/runs.hpp"
#include "driver_stub/hydro/cycle/state.hpp"
#include "driver_stub/hydro/cycle/timing.hpp"
#include "driver_stub/hydro/input/deck.hpp"
#include "driver_stub/hydro/materials/material.hpp"

namespace ver::hydro {

/// Per-material work arrays of a cycle (dense over the cells, like MaterialField).
struct MaterialScratch {
  std::vector<double> vol_new, rho_new, s_old, d;  // d: 6 per cell
  std::vector<double> e_star, p_star, T_star, cs_star, dpdr, dpdt, dedr, dedt, S, dpde, shear;
  std::vector<int> ist, nit;  // nit: 3 per cell
  std::vector<Run> runs;
  // remap: signed flux volume per face (cells + 1) and the extensive sums per cell
  std::vector<double> face_vol, acc_vol, acc_mass, acc_e, acc_s, acc_xv;
  std::vector<Advect> xv_advect;  // remap: each extra variable's advection, contiguous
  void resize(int cells, int nxv);
};

/// The exterior of one side: the state an inflow brings, or the reference of an absorbing
/// (transmissive) side.
struct BoundarySide {
  BoundaryKind kind = BoundaryKind::kFree;
  double p_ext = 0.0, u_ext = 0.0, z = 0.0;  // traction p_ext + n Z (u - u_ext)
  // the inflow material (Eulerian remap donor)
  int material = -1;
  double rho = 0.0, e = 0.0, p = 0.0, T = 0.0, cs = 0.0, usm = 0.0;
  std::vector<double> xv;
};

/// Why a cycle failed (the cycle is then repeated with a smaller step).
struct CycleFailure {
  bool failed = false;
  int cell = -1;
  int material = -1;
  std::string reason;
};

/// A failure at `cell` (mesh numbering) of `material` (-1: of the cell, not of one material).
inline CycleFailure failure_at(int material, int cell, std::string reason) {
  return CycleFailure{true, cell, material, std::move(reason)};
}

struct Hydro {
  Deck deck;
  std::vector<Material> materials;
  State state;
  Tracers tracers;
  std::vector<MaterialScratch> scratch;
  BoundarySide left, right;
  // per-cell and per-node work arrays
  std::vector<double> v_old, v_new, sigma, q_new, accel, node_mass, u_half;
  std::vector<double> delta, face_mass, node_momentum, node_ke;  // remap: per face / node
  std::vector<double> power_lagrange;  // remap: sigma du of the Lagrangian cells at n+1
  std::vector<double> work_materials;  // M de of the cell's materials in the Lagrangian step
  std::vector<double> centre_u;        // remap: the velocity each cell centre's mass flux carries
  std::vector<double> centre_full;     // remap: its van Leer value, before the loss limiter
  std::vector<double> node_blend;      // remap: 1 van Leer, 0 donor cell, of a node's outflows
  HostClocks clocks;                   // wall time of the host materials' block calls (timing.json)
  double t_calls = 0.0;  // the time of the materials' block calls: t(n+1) during a step (cycle.cpp)
  int nmat() const { return static_cast<int>(materials.size()); }
  int cells() const { return state.cells; }
  int nblk() const { return deck.control.block; }
};

/// Builds the materials (through the hooks for VER), the mesh and the initial state from the
/// inserts, and evaluates the initial thermodynamic state. Throws DeckError.
Hydro make_hydro(Deck deck, const std::string& vp_file);

/// Runs the VER hooks' blocks on `threads` threads from now on (1: the caller only).
void use_threads(Hydro& h, int threads);

}  // namespace ver::hydro
