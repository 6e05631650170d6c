#include "driver_stub/hydro/cycle/boundary.hpp"

#include <fmt/format.h>

#include <cmath>

#include "driver_stub/hydro/cycle/thermo.hpp"
#include "driver_stub/hydro/cycle/units.hpp"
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
  if (m.eos == EosKind::kVer) {
    // the inflow is a VER state at rest in its reference extra variables: take them from a
    // cell of the initial state filled with the material, else refuse
    deck_fail(h.deck.file, spec.line, "inflow",
              "an inflow of a VER material is not supported (use a host material)");
  }
  if (st.energy) {
    side.e = *st.energy;
  } else if (m.eos == EosKind::kIdealGas) {
    side.e = st.pressure ? m.gas.energy_at_pressure(st.density, *st.pressure)
                         : m.gas.energy_at(st.density, st.temperature.value_or(kRoomTemperature));
  } else {
    side.e = m.mg.energy_at(st.density, st.temperature.value_or(m.mg.params().t0));
    if (st.pressure) {
      double p = 0.0, T = 0.0, cs = 0.0, dpde = 0.0;
      const double e0 = 0.0;
      m.mg.energy_block(1, &st.density, &e0, &p, &T, &cs, &dpde);
      side.e = (*st.pressure - p) / dpde;
    }
  }
  double dpde = 0.0;
  const int bad = m.eos == EosKind::kIdealGas
                      ? m.gas.energy_block(1, &side.rho, &side.e, &side.p, &side.T, &side.cs, &dpde)
                      : m.mg.energy_block(1, &side.rho, &side.e, &side.p, &side.T, &side.cs, &dpde);
  if (bad >= 0)
    deck_fail(h.deck.file, spec.line, "inflow", "the inflow state is outside the material's EOS");
  double shear = 0.0;
  if (m.strength == StrengthKind::kSteinbergGuinan) {
    double s6[6] = {0, 0, 0, 0, 0, 0}, d6[6] = {0, 0, 0, 0, 0, 0}, eps = 0.0;
    m.sg.update_block(1, 0.0, &side.rho, &side.p, &side.T, d6, s6, &eps, 1, &shear);
  }
  side.usm = side.rho * side.cs * side.cs + 4.0 / 3.0 * shear;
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
