#include "driver_stub/hydro2d/remap/remap2d.hpp"

#include "driver_stub/hydro2d/remap/remap_energy2d.hpp"
#include "driver_stub/hydro2d/remap/remap_momentum2d.hpp"
#include "driver_stub/hydro2d/remap/remap_work.hpp"
#include "driver_stub/hydro2d/remap/sweep_materials.hpp"
#include "driver_stub/hydro2d/remap/sweep_partition.hpp"
#include "driver_stub/hydro2d/remap/swept_volumes.hpp"

namespace ver::hydro2d {

Remap2dReport remap2d(State2d& s, const std::vector<hydro::Material>& materials,
                      const Remap2dOptions& options) {
  Remap2dWork w;
  return remap2d(s, materials, options, w);
}

Remap2dReport remap2d(State2d& s, const std::vector<hydro::Material>& materials,
                      const Remap2dOptions& options, Remap2dWork& w) {
  Remap2dReport report;
  for (const hydro::BoundarySide& side : options.edges) {
    if (side.kind != hydro::BoundaryKind::kInflow) continue;
    const bool known = side.material >= 0 && side.material < static_cast<int>(materials.size());
    if (!known || static_cast<int>(side.xv.size()) != materials[side.material].nxv() ||
        !(side.rho > 0.0)) {
      report.failure.failed = true;
      report.failure.reason = "an inflow edge of the remap without its material's state";
      return report;
    }
  }
  w.prepare(s, materials);
  swept_volumes(s, w, options.pool);
  begin_momentum(s, w, options.pool);
  const RzMesh& m = s.mesh;
  // Strang-like alternation: r then z on even cycles, z then r on odd ones
  const bool r_first = s.cycle % 2 == 0;
  for (int pass = 0; pass < 2; ++pass) {
    const Axis axis{(pass == 0) == r_first, m.nr, m.nz};
    if (!partition_sweep(s, axis, options, w, report)) return report;
    material_sweep(s, materials, axis, options, w, pass == 1);
    momentum_sweep(s, axis, options, w);
  }
  report.most_negative_loss =
      return_kinetic_energy(s, w, options.debar, options.edges, options.pool);
  report.first_order_faces = w.first_order_faces;
  report.discards = w.discards.count;
  report.discarded_mass = w.discards.mass;
  report.discarded_energy = w.discards.energy;
  for_rows(options.pool, m.nz + 1, [&](int, int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i <= m.nr; ++i) {
        s.r[m.node(i, j)] = m.r[i];
        s.z[m.node(i, j)] = m.z[j];
      }
  });
  return report;
}

}  // namespace ver::hydro2d
