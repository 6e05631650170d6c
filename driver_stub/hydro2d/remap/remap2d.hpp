// The Eulerian remap of the 2D host (docs/host2d.md, "Remap"): after the Lagrangian step,
// every material's volume, mass, energy, stress deviator and extra variables (by their IADVCT
// flag) go back to the fixed mesh by directionally split sweeps (r then z on even cycles, z
// then r on odd ones), each a 1D remap along the mesh's rows or columns with the 1D host's
// conventions: volume fluxes of each material from Youngs' PLIC in mixed cells, van Leer
// limited values within each material, the void as the unfilled part of a cell; the node
// momentum through the dual cells of each sweep, and DeBar's return of the kinetic energy the
// momentum remap removes to the internal energy.
#pragma once

#include <array>
#include <vector>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro2d/cycle/state2d.hpp"

namespace ver::hydro2d {

struct Remap2dOptions {
  double vf_min = 1e-10;  // smaller volume fractions are removed at the end (and counted)
  // smaller mass fractions are discarded at the end, their volume, mass and energy given to the
  // cell's other materials (trace_discard.hpp; 0: none)
  double mf_min = 0.0;
  bool debar = true;  // the kinetic energy the momentum remap removes goes to the cells
  // node velocities carried van Leer limited (second order); false: the upwind node's
  // (donor cell), whose loss is >= 0 at every node (remap_energy2d.hpp)
  bool momentum_second_order = true;
  // interface normals refined by LVIRA from Youngs' (lvira.hpp): exact for straight lines,
  // about 10 times the cost of the mixed cells' reconstruction
  bool lvira = false;
  // what the exterior of each edge (0: r = r0, 1: r = r1, 2: z = z0, 3: z = z1) brings in
  // through a face whose swept volume points into the mesh: kFree void; kInflow its material
  // at (rho, e, no deviator, xv) with the velocity u_ext normal to the edge (positive along
  // +r or +z; the tangential one the edge node's); kWall and kTransmissive the edge cell's
  // content and the edge node's velocity (as in 1D); after the sweeps a wall edge's nodes
  // have no normal velocity (the kinetic energy that takes is part of DeBar's loss)
  std::array<hydro::BoundarySide, 4> edges{};
  // the host's threads (none: the caller's): the sweeps' lines run on them in fixed chunks,
  // so the result does not depend on the thread count
  hydro::BlockPool* pool = nullptr;
};

/// The edge of the sweep's face p (0 or length) of a line: 0..3 as in Remap2dOptions::edges.
inline int edge_index(bool along_r, int p) {
  return (along_r ? 0 : 2) + (p == 0 ? 0 : 1);
}

/// What a remap did: a failure (the cycle is then cut), and the interface solves' statistics.
struct Remap2dReport {
  hydro::CycleFailure failure;
  long cuts = 0;                    // line constant solves
  int cut_iterations_max = 0;       // the most one took
  long cut_failures = 0;            // solves that did not converge (their best estimate is used)
  double most_negative_loss = 0.0;  // the most negative kinetic-energy loss of a node, erg
  long first_order_faces = 0;       // dual faces the momentum safeguard set to donor cell
  int lvira_iterations_max = 0;     // the most one LVIRA search took (options.lvira)
  long lvira_unconverged = 0;       // searches that ended at the cap
  long discards = 0;                // traces discarded by options.mf_min (material-cell pairs)
  double discarded_mass = 0.0;      // their mass, g, and internal energy, erg, given to the
  double discarded_energy = 0.0;    // other materials of their cells
};

/// Remaps s (nodes at their Lagrangian positions, the fields of the moved cells: the contract
/// of state2d.hpp) to s.mesh. Fails, leaving s partly remapped (the caller restores the
/// cycle's saved start), when a moved cell no longer overlaps its fixed cell along r or z, or
/// a face crosses the axis.
Remap2dReport remap2d(State2d& s, const std::vector<hydro::Material>& materials,
                      const Remap2dOptions& options);

struct Remap2dWork;

/// The same with the caller's scratch (remap_work.hpp), kept from one remap to the next (a
/// host's: no allocation per cycle).
Remap2dReport remap2d(State2d& s, const std::vector<hydro::Material>& materials,
                      const Remap2dOptions& options, Remap2dWork& work);

}  // namespace ver::hydro2d
