#include "driver_stub/hydro/remap/remap.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "driver_stub/hydro/remap/remap_energy.hpp"
#include "driver_stub/hydro/remap/remap_fluxes.hpp"
#include "driver_stub/hydro/remap/remap_momentum.hpp"
#include "driver_stub/hydro/remap/remap_partition.hpp"

namespace ver::hydro {

CycleFailure remap(Hydro& h, double dt) {
  State& s = h.state;
  const int n = s.cells;
  for (int i = 0; i <= n; ++i) h.delta[i] = s.x[i] - s.x_fixed[i];
  // every Lagrangian cell must overlap its fixed cell: |displacements| below a cell width
  for (int j = 0; j < n; ++j) {
    const double kept = std::min(s.x[j + 1], s.x_fixed[j + 1]) - std::max(s.x[j], s.x_fixed[j]);
    if (!(kept > 0.0))
      return failure_at(-1, j,
                        fmt::format("the Lagrangian cell moved out of its Eulerian cell (overlap "
                                    "{:.3g} cm)",
                                    kept));
  }
  if (h.deck.control.debar) {
    lagrangian_stress_power(h, dt);
    complete_lagrangian_work(h, dt);
  }
  partition_fluxes(h);
  material_fluxes(h);
  momentum_fluxes(h);
  finish_materials(h);
  s.x = s.x_fixed;
  finish_momentum(h);
  return_kinetic_energy(h);
  return {};
}

}  // namespace ver::hydro
