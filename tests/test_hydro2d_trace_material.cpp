// A cold trace of a gas left in an expanding cell of hot gas (the air left among the JWL
// products in the buried-charge scene, issue 18): the mixed-cell energy update of the
// Lagrangian step (driver_stub/hydro2d/cycle/energy2d.cpp) gives the trace its own p dV, and
// the cell's rest (the nodes' pressure work beyond the materials' p dV, negative here: the hot
// gas pushes the nodes while the trace, of zero modulus, takes the volume) comes from the
// materials in proportion to their internal energy. By mass it took a share of about
// p_cell dV / m_cell per gram from the trace, which has none (e = 0): its energy went negative
// at every step length, the cycle's cuts never helped and the scene's step fell to 1e-17 s.
// A trace in a compressed cell gets the viscous heat by mass (not by its share of the
// compression, which was all of it).
#include <gtest/gtest.h>

#include <cmath>

#include "driver_stub/hydro2d/cycle/thermo2d.hpp"
#include "tests/test_hydro2d_support.hpp"

namespace {

using ver::hydro2d::Geometry;
namespace t2 = ver::test2d;

/// Hot gas (gamma 1.4, rho 1, p 1e10) on 3 x 1 planar cells, walls around; cell (1, 0) also
/// holds 1 % of its volume of a cold trace (rho 1e-15, e = 0); the nodes move apart along r
/// (u_r = -1e4 and 1e4 cm/s at r = 1 and 2, the walls' nodes at rest): the middle cell expands.
ver::hydro2d::Host2d expanding_cell_with_cold_trace() {
  auto s = t2::gas_setup(Geometry::kPlanar, 3, 1, 3.0, 1.0, 1.4, 1e10);
  ver::hydro2d::Gas2d trace;
  trace.name = "trace";
  s.materials.push_back(trace);
  auto h = ver::hydro2d::make_host2d(s);
  auto& st = h.state;
  const int c = st.mesh.cell(1, 0);
  const double v = st.mesh.cell_volume(1, 0);
  auto& hot = st.mats[0];
  auto& cold = st.mats[1];
  hot.vol[c] = 0.99 * v;
  hot.rho[c] = hot.mass[c] / hot.vol[c];
  cold.vol[c] = 0.01 * v;
  cold.rho[c] = 1e-15;
  cold.mass[c] = cold.rho[c] * cold.vol[c];
  cold.e[c] = 0.0;
  for (int j = 0; j <= st.mesh.nz; ++j) {
    st.ur[st.mesh.node(1, j)] = -1e4;
    st.ur[st.mesh.node(2, j)] = 1e4;
  }
  EXPECT_FALSE(ver::hydro2d::finish_thermo2d(h).failed);
  const auto t = ver::hydro2d::totals(st);
  st.initial_mass = t.mass;
  st.initial_energy = t.total();
  return h;
}

TEST(Hydro2dTraceMaterial, ColdTraceInAnExpandingCellKeepsItsEnergy) {
  auto h = expanding_cell_with_cold_trace();
  const int c = h.state.mesh.cell(1, 0);
  const double v0 = h.state.mats[1].vol[c];
  ver::hydro2d::CycleReport2d report;
  ASSERT_NO_THROW(report = ver::hydro2d::run_cycle2d(h, 1.0));
  const auto& cold = h.state.mats[1];
  std::printf("[ ] dt %.3e s, %d attempt(s); the trace: volume x %.3g, e = %.3g erg/g\n",
              report.step.dt, report.attempts, cold.vol[c] / v0, cold.e[c]);
  EXPECT_EQ(report.attempts, 1);  // no cut: the trace's energy does not depend on the step
  EXPECT_GT(cold.vol[c], v0);     // the trace, of zero modulus, takes the cell's expansion
  EXPECT_GE(cold.e[c], 0.0);
  // its own work at zero pressure is zero: nothing else reaches it
  EXPECT_EQ(cold.e[c], 0.0);
  EXPECT_LT(std::abs(ver::hydro2d::energy_error(h.state)), 1e-13);
}

/// The same three cells, the middle one compressed (u_r = 1e4 and -1e4 cm/s at r = 1 and 2):
/// the edge viscosity heats it; its trace (1e-19 g/cm3 at 1e5 erg/g in 10 % of the volume, a
/// modulus of 1e-20 of the hot gas's) takes the whole compression by the sharing rule's V/K.
ver::hydro2d::Host2d compressed_cell_with_trace() {
  auto h = expanding_cell_with_cold_trace();
  auto& st = h.state;
  const int c = st.mesh.cell(1, 0);
  const double v = st.mesh.cell_volume(1, 0);
  auto& hot = st.mats[0];
  auto& trace = st.mats[1];
  hot.vol[c] = 0.9 * v;
  hot.rho[c] = hot.mass[c] / hot.vol[c];
  trace.vol[c] = 0.1 * v;
  trace.rho[c] = 1e-19;
  trace.mass[c] = trace.rho[c] * trace.vol[c];
  trace.e[c] = 1e5;
  for (int j = 0; j <= st.mesh.nz; ++j) {
    st.ur[st.mesh.node(1, j)] = 1e4;
    st.ur[st.mesh.node(2, j)] = -1e4;
  }
  EXPECT_FALSE(ver::hydro2d::finish_thermo2d(h).failed);
  const auto t = ver::hydro2d::totals(st);
  st.initial_mass = t.mass;
  st.initial_energy = t.total();
  return h;
}

// The viscous heat by mass (energy2d.cpp): by the share of the compression the trace, the only
// material compressed, took the cell's whole heat, about q dV / m_trace = 1e24 erg/g per step;
// in the buried-charge scene (Run8, 0.5 cm cells, cell (13, 143) at 112 us) an air trace of
// 1.2e-22 g took 4.2e6 erg in one step (e = 3.6e28 erg/g) and set a step of 1.5e-15 s.
TEST(Hydro2dTraceMaterial, TraceInACompressedCellGetsItsHeatByMass) {
  auto h = compressed_cell_with_trace();
  const int c = h.state.mesh.cell(1, 0);
  const double v0 = h.state.mats[1].vol[c], e0 = h.state.mats[1].e[c];
  const double hot_e0 = h.state.mats[0].e[c];
  ver::hydro2d::CycleReport2d report;
  ASSERT_NO_THROW(report = ver::hydro2d::run_cycle2d(h, 1.0));
  const auto& hot = h.state.mats[0];
  const auto& trace = h.state.mats[1];
  const double squeeze = v0 / trace.vol[c];
  std::printf(
      "[ ] dt %.3e s, %d attempt(s), q %.3g; the trace: volume / %.3g, e %.3g -> %.3g "
      "erg/g; the hot gas: e + %.3g erg/g\n",
      report.step.dt, report.attempts, h.state.q[c], squeeze, e0, trace.e[c], hot.e[c] - hot_e0);
  EXPECT_GT(h.state.q[c], 0.0);  // the viscosity works
  EXPECT_GT(squeeze, 1.5);       // the trace takes the compression
  // its own p dV (adiabatic: e (V0 / V)^0.4, less in the step's midpoint rule) and at most the
  // hot gas's specific heat: nothing scales with 1 / m_trace
  EXPECT_LT(trace.e[c], e0 * std::pow(squeeze, 0.4) + 2.0 * (hot.e[c] - hot_e0));
  EXPECT_GT(trace.e[c], e0);
  EXPECT_LT(std::abs(ver::hydro2d::energy_error(h.state)), 1e-13);
}

}  // namespace
