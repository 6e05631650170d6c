// A cold trace of a gas in an expanding mixed cell of hot gas, Eulerian (the 1D counterpart of
// tests/test_hydro2d_trace_material.cpp): the sharing rule gives the trace, of zero modulus,
// the cell's whole expansion at zero pressure, and the rest of the cell's pressure work (about
// -p_cell dV: complete_lagrangian_work, docs/host.md section 5) was charged to the materials by
// mass, the same erg/g to the trace, which has none.
#include <gtest/gtest.h>

#include <cstdio>

#include "driver_stub/hydro/cycle/cycle.hpp"
#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

/// Hot gas (gamma 1.4, rho 1, p 1e10) on 3 cells of 1 cm between walls, Eulerian; the middle
/// cell also holds 1 % of its volume of a cold trace (rho 1e-15, e = 0).
const char* const kDeck = R"(
control
  tstop = 1.0  mode = eulerian
endcontrol
mesh
  x0 = 0.0  x1 = 3.0  cells = 3
endmesh
eos
  mat1 ideal hot GAMMA = 1.4 CV = 1.0
  mat2 ideal trace GAMMA = 1.4 CV = 1.0
endeos
diatom
  package hot
    material 1  x 0.0 3.0  density 1.0  pressure 1e10
  endpackage
  package trace
    material 2  x 1.0 1.01  density 1e-15  energy 0.0
  endpackage
enddiatom
boundary
  left wall
  right wall
endboundary
)";

TEST(HydroTraceMaterial, ColdTraceInAnExpandingCellKeepsItsEnergy) {
  ver::hydro::Hydro h = ver::test::make(kDeck);
  ver::hydro::State& s = h.state;
  ASSERT_GT(s.mats[1].vol[1], 0.0);
  s.u[1] = -1e4;  // the middle cell's nodes move apart
  s.u[2] = 1e4;
  ver::hydro::State snapshot;
  ver::hydro::CycleReport report;
  ASSERT_NO_THROW(report = ver::hydro::run_cycle(h, 1.0, snapshot));
  std::printf("dt %.3e s, %d attempt(s); the trace: vol %.3g, mass %.3g g, e %.3g erg/g\n",
              report.step.dt, report.attempts, s.mats[1].vol[1], s.mats[1].mass[1], s.mats[1].e[1]);
  EXPECT_EQ(report.attempts, 1);
  EXPECT_GE(s.mats[1].e[1], 0.0);
}

}  // namespace
