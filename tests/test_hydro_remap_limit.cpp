// The node losses of DeBar's correction are never negative (remap_momentum.cpp,
// limit_to_positive_losses; docs/host.md section 5): on a steep, uneven velocity ramp, where the
// van Leer limited velocities of the momentum fluxes would make some nodes' kinetic energy grow
// (the limiter's slope is up to twice the smaller one-sided difference, so the mass a node sends
// out can carry more than its own velocity's share), those nodes send their mass out with their
// own velocity; every node then loses kinetic energy (>= 0 to round-off), momentum is conserved,
// and one remap conserves the total energy to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driver_stub/hydro/cycle/constitutive.hpp"
#include "driver_stub/hydro/cycle/energy.hpp"
#include "driver_stub/hydro/cycle/kick.hpp"
#include "driver_stub/hydro/cycle/lagrange.hpp"
#include "driver_stub/hydro/cycle/timestep.hpp"
#include "driver_stub/hydro/remap/remap.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro::Hydro;

/// One ideal gas at uniform pressure (no node force) between walls, 100 cells of 0.01 cm.
const std::string kGas = ver::test::gas_between_walls_deck("cfl = 0.3  mode = eulerian");

/// Internal energy + 0.5 M u^2 of the stored velocities and the current masses; the momentum.
struct Totals {
  double energy = 0.0, momentum = 0.0;
};

Totals totals_now(const Hydro& h) {
  const ver::hydro::State& s = h.state;
  Totals t;
  for (int j = 0; j < s.cells; ++j) t.energy += s.mats[0].mass[j] * s.mats[0].e[j];
  for (int i = 0; i <= s.cells; ++i) {
    const double m =
        0.5 * ((i > 0 ? s.mats[0].mass[i - 1] : 0.0) + (i < s.cells ? s.mats[0].mass[i] : 0.0));
    t.energy += 0.5 * m * s.u[i] * s.u[i];
    t.momentum += m * s.u[i];
  }
  return t;
}

TEST(HydroRemapLimit, NodeLossesAreNonNegativeOnASteepRampAndEnergyIsConserved) {
  Hydro h = ver::test::make(kGas);
  ver::hydro::State& s = h.state;
  const int n = s.cells;
  // a ramp over 12 nodes whose steps grow geometrically (x3 each node), 0 .. 10 cm/s, a plateau,
  // and a linear ramp back to rest (both ends at rest: nothing crosses the boundaries); the steps
  // are uneven so van Leer's harmonic mean pushes the face velocities towards the steeper side
  for (int i = 0; i <= n; ++i) {
    const int k = std::min(std::max(i - 30, 0), 12);
    const double down = std::min(std::max((70.0 - i) / 10.0, 0.0), 1.0);
    s.u[i] = 10.0 * (std::pow(3.0, k) - 1.0) / (std::pow(3.0, 12) - 1.0) * down;
  }
  const double dt = ver::hydro::choose_dt(h, 1.0).dt;
  ver::hydro::kick(h, 0.5 * dt);  // uniform pressure: no force, u unchanged
  h.u_half = s.u;
  ASSERT_FALSE(ver::hydro::lagrange_move(h, dt).failed);
  ASSERT_FALSE(ver::hydro::update_strength(h, dt).failed);
  ASSERT_FALSE(ver::hydro::update_energy(h).failed);
  s.q = h.q_new;
  const Totals before = totals_now(h);
  const double returned0 = s.balance.remap_ke_returned;
  ASSERT_FALSE(ver::hydro::remap(h, dt).failed);
  const Totals after = totals_now(h);

  int limited = 0;
  double ke_max = 0.0, loss_min = 0.0, loss_sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    limited += h.node_blend[i] < 1.0 ? 1 : 0;
    ke_max = std::max(ke_max, 0.5 * h.node_mass[i] * s.u[i] * s.u[i]);
  }
  for (int i = 0; i <= n; ++i) {
    const double loss = h.node_ke[i];  // return_kinetic_energy leaves each node's loss there
    loss_min = std::min(loss_min, loss);
    loss_sum += loss;
    EXPECT_GE(loss, -1e-14 * ke_max) << "node " << i << ", u " << s.u[i];
  }
  std::printf(
      "limited nodes %d, losses: sum %.3e, min %.3e (largest node KE %.3e); energy "
      "before %.17g after %.17g; momentum %.17g / %.17g\n",
      limited, loss_sum, loss_min, ke_max, before.energy, after.energy, before.momentum,
      after.momentum);
  EXPECT_GT(limited, 0);  // the ramp does make some van Leer losses negative
  EXPECT_GT(loss_sum, 1e-6 * ke_max);
  EXPECT_NEAR(s.balance.remap_ke_returned - returned0, loss_sum, 1e-12 * loss_sum);
  EXPECT_NEAR(after.energy, before.energy, 1e-14 * before.energy);
  EXPECT_NEAR(after.momentum, before.momentum, 1e-13 * std::abs(before.momentum));
}

}  // namespace
