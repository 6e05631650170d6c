// The remap's discard of trace materials by mass fraction (Control2d::mf_min,
// driver_stub/hydro2d/remap/trace_discard.hpp, docs/host2d.md "A trace by its mass fraction"):
// the rule in one cell (volume by volume, mass and energy by mass, the cell's mass, volume and
// energy kept; in a cell with void the volume to the void), a run of two gases whose interface
// leaves traces (none below mf_min after any cycle, energy and mass to round-off, the discards
// counted), the time step that skips such a trace, and the restart of a run with it on bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driver_stub/hydro2d/cycle/thermo2d.hpp"
#include "driver_stub/hydro2d/cycle/timestep2d.hpp"
#include "driver_stub/hydro2d/output/restart2d.hpp"
#include "driver_stub/hydro2d/output/series2d.hpp"
#include "driver_stub/hydro2d/remap/trace_discard.hpp"
#include "tests/test_hydro2d_support.hpp"

namespace {

namespace h2 = ver::hydro2d;
namespace t2 = ver::test2d;
using h2::Geometry;

/// The smallest mass fraction of a present material over the mesh.
double smallest_fraction(const h2::State2d& s) {
  double least = 1.0;
  for (int c = 0; c < s.mesh.cells(); ++c) {
    double m = 0.0;
    for (const auto& f : s.mats) m += f.mass[c];
    for (const auto& f : s.mats)
      if (f.present(c)) least = std::min(least, f.mass[c] / m);
  }
  return least;
}

/// One planar cell of three gases at different states: a (2/3 of the volume), b (1/3 less
/// 1e-3) and a hot trace t (1e-3 of the volume at rho 1e-12: mass fraction below 1e-9).
h2::Host2d three_gases_in_one_cell() {
  auto s = t2::gas_setup(Geometry::kPlanar, 1, 1, 1.0, 1.0, 1.4, 1e6);
  for (const char* name : {"b", "t"}) {
    h2::Gas2d g;
    g.name = name;
    g.cv = 1.0;
    s.materials.push_back(g);
  }
  auto h = h2::make_host2d(s);
  auto& st = h.state;
  const double v = st.mesh.cell_volume(0, 0);
  const double vol[3] = {2.0 / 3.0 * v, (1.0 / 3.0 - 1e-3) * v, 1e-3 * v};
  const double rho[3] = {1.0, 3.0, 1e-12}, e[3] = {2.5e6, 1e5, 1e20};
  for (int k = 0; k < 3; ++k) {
    auto& f = st.mats[k];
    f.vol[0] = vol[k];
    f.rho[0] = rho[k];
    f.mass[0] = rho[k] * vol[k];
    f.e[0] = e[k];
  }
  EXPECT_FALSE(h2::finish_thermo2d(h).failed);
  return h;
}

TEST(Hydro2dTraceDiscard, TheTraceGoesToTheOtherMaterialsByVolumeAndByMass) {
  auto h = three_gases_in_one_cell();
  auto& st = h.state;
  const auto& a = st.mats[0];
  const auto& b = st.mats[1];
  const auto& t = st.mats[2];
  const double ma = a.mass[0], mb = b.mass[0], mt = t.mass[0];
  const double va = a.vol[0], vb = b.vol[0], vt = t.vol[0];
  const double ea = a.e[0], eb = b.e[0], et = t.e[0];
  const double energy = ma * ea + mb * eb + mt * et;
  h2::DiscardSums sums;
  h2::discard_traces(st, h.materials, 0, 1e-16, sums);  // its mass fraction is 6e-16
  EXPECT_EQ(sums.count, 0);
  EXPECT_TRUE(t.present(0));
  h2::discard_traces(st, h.materials, 0, 1e-9, sums);
  ASSERT_EQ(sums.count, 1);
  EXPECT_FALSE(t.present(0));
  EXPECT_EQ(t.mass[0], 0.0);
  EXPECT_EQ(sums.mass, mt);
  EXPECT_EQ(sums.energy, mt * et);
  // the volume by volume: both densities change by the same factor, the cell stays full
  const double grow = 1.0 + vt / (va + vb);
  EXPECT_NEAR(a.vol[0] / va, grow, 1e-15);
  EXPECT_NEAR(b.vol[0] / vb, grow, 1e-15);
  EXPECT_NEAR(a.vol[0] + b.vol[0], va + vb + vt, 1e-15 * st.mesh.cell_volume(0, 0));
  // the mass and the energy by mass: both specific energies change by the same amount
  const double share = mt / (ma + mb), de = mt * et / (ma + mb);
  EXPECT_NEAR(a.mass[0], ma * (1.0 + share), 4e-16 * ma);
  EXPECT_NEAR(b.mass[0], mb * (1.0 + share), 4e-16 * mb);
  EXPECT_NEAR(a.e[0] - ea * ma / a.mass[0], de * ma / a.mass[0], 1e-12 * ea);
  EXPECT_NEAR(b.e[0] - eb * mb / b.mass[0], de * mb / b.mass[0], 1e-12 * eb);
  EXPECT_EQ(a.rho[0], a.mass[0] / a.vol[0]);
  const double after = a.mass[0] * a.e[0] + b.mass[0] * b.e[0];
  EXPECT_NEAR(after, energy, 1e-15 * energy);
  EXPECT_NEAR(a.mass[0] + b.mass[0], ma + mb + mt, 4e-16 * (ma + mb));
}

TEST(Hydro2dTraceDiscard, InACellWithVoidTheTraceVolumeGoesToTheVoid) {
  // the cell of the Run3 stall (docs/buried_charge.md): 4 % of it a dense material, 0.5 % a
  // rarefied trace (mass fraction 1e-9), the rest void; given to the dense one by volume, the
  // trace's volume would lower its density by 12 %
  auto h = three_gases_in_one_cell();
  auto& st = h.state;
  auto& a = st.mats[0];
  auto& b = st.mats[1];
  const auto& t = st.mats[2];
  const double v = st.mesh.cell_volume(0, 0);
  a.vol[0] = 0.0;
  b.vol[0] = 0.04 * v;
  b.mass[0] = b.rho[0] * b.vol[0];
  auto& tv = st.mats[2];
  tv.vol[0] = 0.005 * v;
  tv.rho[0] = 1e-9 * b.mass[0] / tv.vol[0] / 2.0;
  tv.mass[0] = tv.rho[0] * tv.vol[0];
  const double rho_b = b.rho[0], mb = b.mass[0], mt = t.mass[0];
  const double energy = mb * b.e[0] + mt * t.e[0];
  h2::DiscardSums sums;
  h2::discard_traces(st, h.materials, 0, 1e-9, sums);
  ASSERT_EQ(sums.count, 1);
  EXPECT_FALSE(t.present(0));
  EXPECT_FALSE(a.present(0));
  EXPECT_EQ(b.vol[0], 0.04 * v);  // the void took the trace's volume
  EXPECT_NEAR(b.rho[0], rho_b * (1.0 + mt / mb), 1e-15 * rho_b);  // only the trace's mass
  EXPECT_NEAR(b.mass[0], mb + mt, 4e-16 * mb);
  EXPECT_NEAR(b.mass[0] * b.e[0], energy, 1e-15 * energy);
  // the same cell full (b fills what the void held): the volume by volume, as before
  tv.vol[0] = 0.005 * v;
  b.vol[0] = v - tv.vol[0];
  b.mass[0] = rho_b * b.vol[0];
  b.rho[0] = rho_b;
  tv.mass[0] = 1e-9 * b.mass[0] / 2.0;
  tv.rho[0] = tv.mass[0] / tv.vol[0];
  h2::discard_traces(st, h.materials, 0, 1e-9, sums);
  EXPECT_EQ(sums.count, 2);
  EXPECT_NEAR(b.vol[0], v, 1e-15 * v);
}

/// The two gases of the restart tests (air with a hot helium cylinder, 9 x 12 cells) in
/// Eulerian mode with mf_min (its interface leaves traces of each in the other's cells).
h2::Host2d eulerian_two_gases(double mf_min, int threads = 1) {
  auto s = t2::two_gases(9, 12);
  s.control.eulerian = true;
  s.control.mf_min = mf_min;
  auto h = h2::make_host2d(s);
  h2::use_threads2d(h, threads);
  return h;
}

constexpr double kEnd = 0.3;
constexpr double kMfMin = 1e-4;

TEST(Hydro2dTraceDiscard, NoTraceLeftAfterAnyCycleAndEnergyAndMassToRoundOff) {
  auto off = eulerian_two_gases(0.0);
  auto on = eulerian_two_gases(kMfMin);
  double least_off = 1.0, least_on = 1.0;
  while (on.state.t < kEnd) {
    h2::run_cycle2d(on, kEnd);
    least_on = std::min(least_on, smallest_fraction(on.state));
  }
  while (off.state.t < kEnd) {
    h2::run_cycle2d(off, kEnd);
    least_off = std::min(least_off, smallest_fraction(off.state));
  }
  const auto& s = on.state;
  const auto t = h2::totals(s);
  const double mass_flows = s.balance.mass_in - s.balance.mass_out - s.balance.mass_removed;
  const double mass_error = (t.mass - s.initial_mass - mass_flows) / s.initial_mass;
  std::printf(
      "[ ] %ld cycles, %ld discards (%.3g g, %.3g erg); smallest mass fraction %.3g (off: %.3g, "
      "%ld cycles); energy error %.2e, mass error %.2e\n",
      s.cycle, on.remap_totals.discards, on.remap_totals.discarded_mass,
      on.remap_totals.discarded_energy, least_on, least_off, off.state.cycle, h2::energy_error(s),
      mass_error);
  EXPECT_LT(least_off, kMfMin);  // without the discard the run has such traces
  EXPECT_GE(least_on, kMfMin);
  EXPECT_GT(on.remap_totals.discards, 0);
  EXPECT_GT(on.remap_totals.discarded_mass, 0.0);
  EXPECT_EQ(off.remap_totals.discards, 0);
  EXPECT_LT(std::abs(h2::energy_error(s)), 1e-13);
  EXPECT_LT(std::abs(mass_error), 1e-14);
}

TEST(Hydro2dTraceDiscard, TheTimeStepSkipsATraceBelowTheMassFraction) {
  auto h = three_gases_in_one_cell();
  h.setup.control.eulerian = true;
  const double with_trace = h2::choose_dt2d(h, 1.0).dt;  // the trace's sound speed: 7.5e9 cm/s
  h.setup.control.mf_min = 1e-9;
  const double skipped = h2::choose_dt2d(h, 1.0).dt;
  h.setup.control.mf_min = 0.0;
  h.state.mats[2].vol[0] = 0.0;  // the cell without the trace
  const double without = h2::choose_dt2d(h, 1.0).dt;
  std::printf("[ ] dt with the trace %.3e s, skipped %.3e s, without it %.3e s\n", with_trace,
              skipped, without);
  EXPECT_LT(with_trace, 1e-3 * without);
  EXPECT_EQ(skipped, without);
}

TEST(Hydro2dTraceDiscard, ARunWithItStoppedAndResumedIsBitForBitTheUninterruptedRun) {
  constexpr long kStop = 23, kLast = 45;
  auto a = eulerian_two_gases(kMfMin);
  h2::Series2d series_a;
  series_a.run_id = "0123456789abcdef";
  while (a.state.cycle < kLast) h2::run_cycle2d(a, kEnd);
  auto b = eulerian_two_gases(kMfMin);
  h2::Series2d series_b = series_a;
  while (b.state.cycle < kStop) h2::run_cycle2d(b, kEnd);
  const long before = b.remap_totals.discards;
  const std::string dump = h2::dump_bytes2d(b, series_b);
  auto c = eulerian_two_gases(kMfMin, 2);  // a new process, on 2 threads
  h2::Series2d series_c;
  h2::read_dump_bytes2d(c, series_c, dump, "the dump");
  while (c.state.cycle < kLast) h2::run_cycle2d(c, kEnd);
  std::printf("[ ] discards: %ld to cycle %ld, %ld after it (%ld in the uninterrupted run)\n",
              before, kStop, c.remap_totals.discards, a.remap_totals.discards);
  EXPECT_GT(before, 0);
  EXPECT_GT(c.remap_totals.discards, 0);
  EXPECT_EQ(before + c.remap_totals.discards, a.remap_totals.discards);
  EXPECT_TRUE(t2::same_state(a.state, c.state));
  EXPECT_EQ(h2::dump_bytes2d(a, series_a), h2::dump_bytes2d(c, series_c));
  // another mf_min is another set-up: its dump is refused
  auto d = eulerian_two_gases(2.0 * kMfMin);
  h2::Series2d series_d;
  EXPECT_THROW(h2::read_dump_bytes2d(d, series_d, dump, "the dump"), std::exception);
}

}  // namespace
