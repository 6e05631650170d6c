#include "driver_stub/hydro/cycle/boundary.hpp"

#include <fmt/format.h>

#include <cmath>

#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

namespace {

/// The inflow's EOS state through the material's own model (a one-cell block).
void inflow_state(Hydro& h, const Boundary& spec, BoundarySide& side) {
  const StateSpec& st = spec.inflow;
  const int k = material_index(h.materials, st.material);
  const Material& m = h.materials[k];
  side.material = k;
  side.rho = st.density;
  side.u_ext = st.velocity;
  InflowState in;
  if (const std::string refused = m.model->inflow(st, in); !refused.empty())
    deck_fail(h.deck.file, spec.line, "inflow", refused);
  side.e = in.e;
  side.p = in.p;
  side.T = in.T;
  side.cs = in.cs;
  side.usm = in.usm;
  side.p_ext = side.p;
  side.z = std::sqrt(side.rho * side.usm);
  side.xv.assign(static_cast<std::size_t>(m.nxv()), 0.0);
  for (int r = 0; r < m.nxv(); ++r) side.xv[r] = m.vars[r].init;
}

}  // namespace

void setup_boundary(Hydro& h, const Boundary& spec, bool left_side, BoundarySide& side) {
  side.kind = spec.kind;
  const int cell = left_side ? 0 : h.cells() - 1;
  const int node = left_side ? 0 : h.cells();
  if (spec.kind == BoundaryKind::kInflow) {
    inflow_state(h, spec, side);
  } else if (spec.kind == BoundaryKind::kWall) {
    // The wall holds from t = 0: a node the deck set moving would be stopped by the first kick
    // with its kinetic energy unaccounted, and the first step, chosen before that, would crush
    // the wall cell in one step (docs/host.md, section 4).
    h.state.u[node] = 0.0;
  } else if (spec.kind == BoundaryKind::kTransmissive) {
    double p = 0.0;
    const double v = h.state.x[cell + 1] - h.state.x[cell];
    for (const auto& f : h.state.mats)
      if (f.present(cell)) p += f.vol[cell] / v * f.p[cell];
    side.p_ext = p;
    side.u_ext = h.state.u[node];
  }
}

double boundary_impedance(const Hydro& h, const BoundarySide& side, int cell) {
  switch (side.kind) {
    case BoundaryKind::kFree:
    case BoundaryKind::kWall:
      return 0.0;
    case BoundaryKind::kInflow:
      return side.z;
    case BoundaryKind::kTransmissive: {
      double z = 0.0;
      const double v = h.state.x[cell + 1] - h.state.x[cell];
      for (const auto& f : h.state.mats)
        if (f.present(cell) && f.rho[cell] > 0.0)
          z += f.vol[cell] / v * std::sqrt(f.rho[cell] * std::max(f.usm[cell], 0.0));
      return z;
    }
  }
  return 0.0;
}

}  // namespace ver::hydro
