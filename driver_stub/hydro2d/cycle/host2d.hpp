// The 2D host: the set-up, the state and the per-cycle work arrays, allocated once. The parts
// of a cycle are free functions in their own files (timestep2d, lagrange2d, forces2d,
// boundary2d, energy2d, thermo2d).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro/cycle/runs.hpp"
#include "driver_stub/hydro/cycle/timing.hpp"
#include "driver_stub/hydro/materials/material.hpp"
#include "driver_stub/hydro2d/cycle/setup2d.hpp"
#include "driver_stub/hydro2d/cycle/state2d.hpp"
#include "driver_stub/hydro2d/lagrangian/area_forces2d.hpp"
#include "driver_stub/hydro2d/mesh/shape_integrals.hpp"
#include "driver_stub/hydro2d/remap/remap2d.hpp"
#include "driver_stub/hydro2d/remap/remap_work.hpp"

namespace ver::hydro2d {

/// Why a cycle failed: the 1D host's (the cycle is then repeated with a smaller step).
using Failure2d = hydro::CycleFailure;

/// Per-material work arrays of a cycle (dense over the cells). The predictor's state at
/// n + 1/2 (vol, rho, e in; p, T, cs, dpde from the EOS), the commit's outputs (p_new, T_new,
/// cs_new), and the 1D host's work arrays of a material call (hydro::MaterialSpan: rho_new, d
/// with 6 per cell, shear, the EOS derivatives, S, ist, nit with 3 per cell).
struct MaterialWork2d {
  std::vector<double> vol0;  // the material's volume at n
  std::vector<double> vol_half, rho_half, e_half, p_half, T_half, cs_half, dpde;
  std::vector<double> p_new, T_new, cs_new;
  std::vector<double> rho_new, d, shear, dpdr, dpdt, dedr, dedt, S;
  std::vector<int> ist, nit;
  std::vector<hydro::Run> runs;  // runs of present cells along rows
};

/// What the material calls of one chunk of rows count (merged in chunk order after each pass).
struct ChunkCalls2d {
  hydro::Counters counters;
  hydro::WallClock eos, strength;
};

struct Work2d {
  std::vector<double> r0, z0, ur0, uz0;   // nodes at the start of the step
  std::vector<double> node_mass, fr, fz;  // node masses and forces
  std::vector<double> ext_r, ext_z;       // exterior forces of the sides (explicit part), dyn
  std::vector<double> imp_r, imp_z;       // transmissive sides: impedance times area, g/s
  std::vector<double> v0, v_half, v1;     // cell volumes at n, n + 1/2, n + 1
  std::vector<double> p_cell, rho_cell, c_cell;  // cell pressure, density, sound speed at n + 1/2
  std::vector<double> fp, fq;  // corner forces of pressure and viscosity: 8 per cell (r, z of 4)
  std::vector<double> fs;      // corner forces of the stress deviator (deviator2d.hpp), 8 per cell
  std::vector<double> s_cell;  // the cells' deviator at n: rr, zz, tt, rz (4 per cell)
  std::vector<ShapeIntegrals> shape;  // the cells' shape integrals at n + 1/2 (with deviators)
  bool deviators = false;             // any cell's deviator nonzero this step
  std::vector<double> p_ext;       // the boundary cells' initial pressure: r-low and r-high sides
                                   // (nz each, by row), then z-low and z-high (nr each, by column)
  std::array<double, 4> z_side{};  // an inflow side's impedance sqrt(rho usm), g/(cm2 s)
  // an inflow side's state as the Eulerian remap's edge brings it in (material, rho, e, p, T,
  // cs, usm, the extra variables' initial values, u_ext the normal velocity along +r or +z)
  std::array<hydro::BoundarySide, 4> inflow_edge{};
  std::vector<MaterialWork2d> mats;
  std::vector<Failure2d> chunk_failures;  // one per chunk of rows (rows2d.hpp)
  std::vector<double> chunk_removed;      // energy_removed's part of each chunk
  std::vector<ChunkCalls2d> chunk_calls;  // the material calls' counters of each chunk
  std::vector<char> chunk_flags;          // a yes or no of each chunk
  AreaWork2d area;  // the area-weighted forces' scratch (Control2d::area_weighted)
};

/// Wall and CPU time of the cycle's parts, whole-mesh calls (timing.json, never a test).
struct Clocks2d {
  hydro::WallClock timestep, lagrange, thermo;
  hydro::WallClock remap;       // Eulerian mode
  hydro::HostClocks materials;  // the host materials' EOS and strength calls, per material
};

struct Host2d {
  Setup2d setup;
  std::vector<hydro::Material> materials;  // the 1D host's materials, in setup.materials' order
  State2d state;
  State2d snapshot;  // the start of the cycle, for a repeated step
  Work2d work;
  std::shared_ptr<hydro::BlockPool> pool;  // threads over blocks of rows (none: one thread)
  Clocks2d clocks;
  // Eulerian mode: the remaps' statistics summed over the cycles (cuts, iterations, the most
  // negative node loss, the faces set to donor cell; a failure is never kept here)
  Remap2dReport remap_totals;
  Remap2dWork remap_work;  // the remap's scratch, kept from one cycle to the next
  // the time of the materials' block calls: t(n+1) during a step (cycle2d.cpp), 0 at set-up (a
  // programmed burn's fraction F(t); the 1D host's Hydro::t_calls)
  double t_calls = 0.0;
  int nmat() const { return static_cast<int>(materials.size()); }
  Boundary2d side(Side s) const { return setup.sides[static_cast<int>(s)]; }
};

/// The host of a set-up: the materials (a Material2d without a model becomes the 1D host's
/// ideal gas), the mesh, the regions' materials and velocities, the initial thermodynamic state
/// (as the 1D host: the materials' initial values, their own start, the EOS, the initial
/// strength, the EOS again) and the initial mass and energy. Throws std::invalid_argument
/// naming the bad value (a mesh error, an axis side off r = 0, a region without material or
/// with a density its material refuses, no material in a cell: the 2D host has no void yet).
Host2d make_host2d(const Setup2d& setup);

/// Runs the cycle's loops on `threads` threads from now on (1: the caller only); the results
/// do not depend on it. The VER materials get the pool for their NBLK blocks (material_calls2d).
void use_threads2d(Host2d& h, int threads);

}  // namespace ver::hydro2d
