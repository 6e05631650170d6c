// DeBar's correction of the Eulerian remap (remap_energy.hpp, docs/host.md section 5): one remap
// conserves the total energy (internal + 0.5 M u^2 of the velocities it moves, with what crosses
// the boundary) to round-off, in Sod's tube and in a copper flyer on VER sand, mixed cells and
// void included; with `debar off` the same remap loses exactly the kinetic energy the summary
// reports and changes nothing else (masses, momenta: bit for bit); on the runs the correction
// closes most of the energy balance, and with its time centring all of it for one material.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "driver_stub/hydro/cycle/constitutive.hpp"
#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/cycle/energy.hpp"
#include "driver_stub/hydro/cycle/kick.hpp"
#include "driver_stub/hydro/cycle/lagrange.hpp"
#include "driver_stub/hydro/cycle/timestep.hpp"
#include "driver_stub/hydro/remap/remap.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro::Hydro;

std::string sod_deck(const std::string& control) {
  std::ifstream in(ver::test::kDeckDir + "/sod.in");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text.replace(text.find("mode = lagrangian"), 17, "mode = eulerian  " + control);
  return text;
}

/// A copper flyer with a free rear (void enters the mesh behind it) on VER sand, 3 km/s.
std::string flyer_deck(const std::string& control) {
  ver::test::CopperOnSand d;
  d.tstop = 2e-6;
  d.cells = 80;
  d.left = "left free";
  d.control = control;
  return ver::test::copper_on_sand_deck(d);
}

/// Internal energy + 0.5 M u^2 with the stored (half-step) velocities and the current masses.
double total_energy(const Hydro& h) {
  const ver::hydro::State& s = h.state;
  std::vector<double> m(static_cast<std::size_t>(s.cells), 0.0);
  double e = 0.0;
  for (const auto& f : s.mats)
    for (int j = 0; j < s.cells; ++j) {
      m[j] += f.mass[j];
      e += f.mass[j] * f.e[j];
    }
  for (int i = 0; i <= s.cells; ++i) {
    const double node = 0.5 * ((i > 0 ? m[i - 1] : 0.0) + (i < s.cells ? m[i] : 0.0));
    e += 0.5 * node * s.u[i] * s.u[i];
  }
  return e;
}

/// What the boundary and the vfmin removal took: out + removed - in.
double boundary_terms(const Hydro& h) {
  const ver::hydro::Balance& b = h.state.balance;
  return b.energy_out + b.energy_removed - b.energy_in;
}

struct RemapEnergy {
  double before = 0.0, after = 0.0;  // total energy, after + boundary terms
  double loss = 0.0;                 // the summary's remap_kinetic_loss of this remap
};

/// Runs to t (with the correction), then one cycle's Lagrangian part (the cycle's order) and one
/// remap alone, with the correction on or off.
RemapEnergy one_remap(Hydro& h, double t, bool debar) {
  ver::test::run_to(h, t);
  h.deck.control.debar = debar;
  ver::hydro::State& s = h.state;
  const double dt = ver::hydro::choose_dt(h, 1.0).dt;
  ver::hydro::kick(h, 0.5 * (s.dt_prev + dt));
  h.u_half = s.u;
  EXPECT_FALSE(ver::hydro::lagrange_move(h, dt).failed);
  EXPECT_FALSE(ver::hydro::update_strength(h, dt).failed);
  EXPECT_FALSE(ver::hydro::update_energy(h).failed);
  s.q = h.q_new;
  RemapEnergy r;
  r.before = total_energy(h) + boundary_terms(h);
  const double loss0 = s.balance.remap_ke_loss;
  const double work0 = s.balance.remap_lagrangian_work;
  EXPECT_FALSE(ver::hydro::remap(h, dt).failed);
  // the Lagrangian step's work completed in mixed cells (complete_lagrangian_work) is not the
  // remap's: without it the remap conserves
  r.after = total_energy(h) + boundary_terms(h) - (s.balance.remap_lagrangian_work - work0);
  r.loss = s.balance.remap_ke_loss - loss0;
  return r;
}

void expect_conserved(const std::string& deck, double t, double min_loss) {
  Hydro a = ver::test::make(deck);
  const RemapEnergy r = one_remap(a, t, true);
  std::printf("debar on: E before %.17g, after %.17g (relative %.2e), loss returned %.3e\n",
              r.before, r.after, (r.after - r.before) / r.before, r.loss / r.before);
  EXPECT_GT(r.loss, min_loss * r.before);  // the remap does dissipate kinetic energy here
  EXPECT_NEAR(r.after, r.before, 1e-13 * r.before);

  Hydro b = ver::test::make(deck);
  const RemapEnergy q = one_remap(b, t, false);
  std::printf("debar off: lost %.3e (relative), summary's loss %.3e\n",
              (q.before - q.after) / q.before, q.loss / q.before);
  EXPECT_DOUBLE_EQ(q.loss, r.loss);  // the same remap: the same kinetic energy
  EXPECT_NEAR(q.before - q.after, q.loss, 1e-13 * q.before);
  // the switch changes the internal energy only: masses and velocities are bit for bit equal
  EXPECT_TRUE(ver::test::same_bits(a.state.u, b.state.u));
  for (int k = 0; k < a.nmat(); ++k) {
    EXPECT_TRUE(ver::test::same_bits(a.state.mats[k].mass, b.state.mats[k].mass));
    EXPECT_TRUE(ver::test::same_bits(a.state.mats[k].vol, b.state.mats[k].vol));
  }
  // nothing returned by the switched-off remap (the earlier ones, with it on, returned theirs)
  EXPECT_NEAR(b.state.balance.remap_ke_returned, a.state.balance.remap_ke_returned - r.loss,
              1e-12 * a.state.balance.remap_ke_returned);
}

TEST(HydroRemapEnergy, SodRemapConservesTotalEnergyToRoundOff) {
  expect_conserved(sod_deck(""), 0.05, 1e-7);
}

TEST(HydroRemapEnergy, CopperOnSandRemapConservesTotalEnergyToRoundOff) {
  expect_conserved(flyer_deck(""), 1e-6, 1e-7);
}

/// The run's energy balance with and without the correction.
double run_balance(const std::string& text, double t) {
  Hydro h = ver::test::make(text);
  ver::test::run_to(h, t);
  const ver::hydro::BalanceReport b = ver::hydro::balance(h);
  EXPECT_LT(std::abs(b.mass_error), 1e-13);
  return b.energy_error;
}

TEST(HydroRemapEnergy, CorrectionClosesMostOfTheRunsBalance) {
  const double sod_on = run_balance(sod_deck(""), 0.2);
  const double sod_off = run_balance(sod_deck("debar = off"), 0.2);
  const double cu_on = run_balance(flyer_deck(""), 2e-6);
  const double cu_off = run_balance(flyer_deck("debar = off"), 2e-6);
  std::printf("energy balance, on / off: Sod %.2e / %.2e, copper on sand %.2e / %.2e\n", sod_on,
              sod_off, cu_on, cu_off);
  EXPECT_LT(std::abs(sod_on), 0.25 * std::abs(sod_off));
  EXPECT_LT(std::abs(cu_on), 0.1 * std::abs(cu_off));
}

/// The mixed and void cells' share of the balance (complete_lagrangian_work): the copper flyer
/// with a free rear on VER sand, where the contact is a mixed cell and void enters behind the
/// flyer; the materials' work (s - p - q)_m dV_m of the sharing rule is not the cell's sigma dV
/// there. Completing it closes the run's balance to the single-material level.
TEST(HydroRemapEnergy, MixedCellWorkClosesTheFlyersBalance) {
  Hydro h = ver::test::make(flyer_deck(""));
  ver::test::run_to(h, 2e-6);
  const ver::hydro::BalanceReport b = ver::hydro::balance(h);
  const ver::hydro::Balance& s = h.state.balance;
  std::printf(
      "copper on sand, free rear: energy balance %.2e, mixed-cell work %.3e (relative "
      "%.2e)\n",
      b.energy_error, s.remap_lagrangian_work, s.remap_lagrangian_work / h.state.initial_energy);
  // measured -1.9e-6 with 2.4e-4 of work completed: the balance without it was 130 times worse
  EXPECT_LT(std::abs(b.energy_error), 5e-6);
  EXPECT_GT(std::abs(s.remap_lagrangian_work), 1e-4 * h.state.initial_energy);
  EXPECT_LT(std::abs(b.energy_error),
            0.02 * std::abs(s.remap_lagrangian_work) / h.state.initial_energy);
}

/// Copper on copper at 9 km/s (inflow, one material: no mixed cell, no void), 200 cells.
std::string copper_deck(const std::string& control) {
  return R"(
control
  tstop = 1.0e-06  cfl = 0.3  qlin = 0.1  mode = eulerian  )" +
         control + R"(
endcontrol
mesh
  x0 = 0.0  x1 = 4.0  cells = 200
endmesh
eos
  mat1 mgrun copper
endeos
diatom
  package flyer
    material 1  x 0.0 1.5  density 8.93  velocity 9.0e5
  endpackage
  package target
    material 1  x 1.5 4.0  density 8.93
  endpackage
enddiatom
boundary
  left inflow material 1 density 8.93 velocity 9.0e5
  right free
endboundary
)";
}

TEST(HydroRemapEnergy, TimeCentringClosesTheBalanceOfOneMaterial) {
  const double on = run_balance(copper_deck(""), 1e-6);
  const double off = run_balance(copper_deck("debar = off"), 1e-6);
  std::printf("copper on copper, 9 km/s: energy balance %.2e, debar off %.2e\n", on, off);
  EXPECT_LT(std::abs(on), 1e-6);  // measured -2.6e-7
  EXPECT_GT(std::abs(off), 1e-2);
}

TEST(HydroRemapEnergy, DeckSwitchIsCheckedAndDefaultsOn) {
  EXPECT_TRUE(ver::test::make(sod_deck("")).deck.control.debar);
  EXPECT_FALSE(ver::test::make(sod_deck("debar = off")).deck.control.debar);
  try {
    ver::test::make(sod_deck("debar = maybe"), "sod_variant.in");
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sod_variant.in:"), std::string::npos) << what;
    EXPECT_NE(what.find("debar"), std::string::npos) << what;
    EXPECT_NE(what.find("on, off"), std::string::npos) << what;
  }
}

}  // namespace
