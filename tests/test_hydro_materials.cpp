// The host's own materials and the mixed-cell rule: Mie-Grueneisen copper (reference state,
// Hugoniot, sound speed, temperature round trip), Steinberg-Guinan (elastic loading, yield cap,
// melt), the ideal gas, and the volume sharing of a mixed cell.
#include <gtest/gtest.h>

#include <cmath>

#include "driver_stub/hydro/cycle/volume_share.hpp"
#include "driver_stub/hydro/materials/ideal_gas.hpp"
#include "driver_stub/hydro/materials/mie_gruneisen.hpp"
#include "driver_stub/hydro/materials/steinberg_guinan.hpp"

namespace {

using ver::hydro::MieGruneisen;
using ver::hydro::MieGruneisenParams;

struct MgState {
  double p, T, cs, dpde;
};

MgState eval(const MieGruneisen& mg, double rho, double e) {
  MgState s{};
  EXPECT_EQ(mg.energy_block(1, &rho, &e, &s.p, &s.T, &s.cs, &s.dpde), -1);
  return s;
}

TEST(HydroMaterials, CopperReferenceStateAndHugoniot) {
  const MieGruneisenParams k;
  const MieGruneisen mg(k);
  const MgState ref = eval(mg, k.rho0, 0.0);
  EXPECT_EQ(ref.p, 0.0);
  EXPECT_NEAR(ref.cs, k.c0, 1e-9 * k.c0);  // (dp/drho)_e + p/rho^2 dp/de at the reference
  EXPECT_NEAR(ref.T, k.t0, 1e-12);
  EXPECT_EQ(mg.energy_at(k.rho0, k.t0), 0.0);
  EXPECT_DOUBLE_EQ(ref.dpde, k.rho0 * k.gamma0);
  // on the Hugoniot: p = rho0 Us up with Us = C0 + s up and e = up^2 / 2
  for (const double up : {2e4, 1e5, 3e5}) {
    const double us = k.c0 + k.s * up;
    const double rho = k.rho0 * us / (us - up);
    const MgState h = eval(mg, rho, 0.5 * up * up);
    EXPECT_NEAR(h.p, k.rho0 * us * up, 1e-9 * k.rho0 * us * up) << up;
    EXPECT_GT(h.T, k.t0);  // shock heating
  }
  // the temperature form inverts the energy form
  for (const double rho : {8.0, 8.93, 10.5})
    for (const double T : {0.01, 0.03, 0.1}) {
      const MgState s = eval(mg, rho, mg.energy_at(rho, T));
      EXPECT_NEAR(s.T, T, 1e-9) << rho << " " << T;
    }
  // out of range: no state beyond the Hugoniot's limit, rho <= 0
  double rho = 40.0, e = 0.0, p = 0, T = 0, cs = 0, d = 0;
  EXPECT_EQ(mg.energy_block(1, &rho, &e, &p, &T, &cs, &d), 0);
  rho = -1.0;
  EXPECT_EQ(mg.energy_block(1, &rho, &e, &p, &T, &cs, &d), 0);
}

TEST(HydroMaterials, SteinbergGuinanElasticThenYield) {
  const ver::hydro::SteinbergGuinanParams k;
  const ver::hydro::SteinbergGuinan sg(k, 8.93);
  double s[6] = {0, 0, 0, 0, 0, 0}, eps = 0.0, g = 0.0;
  const double rho = 8.93, p = 0.0, T = 300.0 / 11604.51812;
  const double dt = 1e-9, d11 = -1e5;  // uniaxial compression
  const double d[6] = {d11, 0, 0, 0, 0, 0};
  sg.update_block(1, dt, &rho, &p, &T, d, s, &eps, 1, &g);
  EXPECT_NEAR(g, k.g0, 1e-6 * k.g0);
  EXPECT_NEAR(s[0], 2.0 * k.g0 * dt * (2.0 / 3.0) * d11, 1e-6 * std::abs(s[0]));  // elastic
  EXPECT_NEAR(s[1], -0.5 * s[0], 1e-9 * std::abs(s[0]));
  EXPECT_EQ(eps, 0.0);
  for (int i = 0; i < 200; ++i) sg.update_block(1, dt, &rho, &p, &T, d, s, &eps, 1, &g);
  // plastic: von Mises stress = Y (work hardened, explicitly: with the plastic strain at the
  // start of the step), s11 = -2/3 Y in uniaxial strain
  const double y = std::min(k.y0 * std::pow(1.0 + k.beta * eps, k.n), k.ymax);
  EXPECT_GT(eps, 0.0);
  EXPECT_NEAR(s[0], -2.0 / 3.0 * y, 1e-3 * y);
  const double hot = 2000.0 / 11604.51812;  // above the melt temperature
  sg.update_block(1, dt, &rho, &p, &hot, d, s, &eps, 1, &g);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(g, 0.0);
}

TEST(HydroMaterials, IdealGas) {
  const ver::hydro::IdealGas gas(ver::hydro::IdealGasParams{1.4, 2.5});
  const double rho = 1.0, e = 2.5;
  double p = 0, T = 0, cs = 0, dpde = 0;
  EXPECT_EQ(gas.energy_block(1, &rho, &e, &p, &T, &cs, &dpde), -1);
  EXPECT_DOUBLE_EQ(p, 1.0);
  EXPECT_DOUBLE_EQ(T, 1.0);
  EXPECT_DOUBLE_EQ(cs, std::sqrt(1.4));
  EXPECT_DOUBLE_EQ(gas.energy_at_pressure(rho, 1.0), 2.5);
  const double negative = -1.0;
  EXPECT_EQ(gas.energy_block(1, &rho, &negative, &p, &T, &cs, &dpde), 0);
}

TEST(HydroMaterials, MixedCellVolumeSharing) {
  using ver::hydro::share_volume;
  {  // a pure cell takes the new volume exactly
    double vm[2] = {1.0, 0.0};
    const double p[2] = {1.0, 0.0}, K[2] = {1.0, 0.0};
    share_volume(2, 1.0, 0.7, vm, p, K);
    EXPECT_EQ(vm[0], 0.7);
    EXPECT_EQ(vm[1], 0.0);
  }
  {  // two materials: shares proportional to V/K, so equal pressure increments
    double vm[2] = {0.5, 0.5};
    const double p[2] = {1.0, 2.0}, K[2] = {100.0, 10.0};
    share_volume(2, 1.0, 0.9, vm, p, K);
    EXPECT_NEAR(vm[0] + vm[1], 0.9, 1e-15);
    EXPECT_NEAR(-(vm[0] - 0.5) / 0.5 * 100.0, -(vm[1] - 0.5) / 0.5 * 10.0, 1e-12);
  }
  {  // compression closes the void first
    double vm[1] = {0.6};
    const double p[1] = {1.0}, K[1] = {10.0};
    share_volume(1, 1.0, 0.8, vm, p, K);
    EXPECT_EQ(vm[0], 0.6);
    share_volume(1, 0.8, 0.5, vm, p, K);  // 0.2 of void left: closed, 0.1 compresses
    EXPECT_NEAR(vm[0], 0.5, 1e-15);
  }
  {  // expansion with void: the material expands to zero pressure, the void takes the rest
    double vm[1] = {0.5};
    const double p[1] = {1.0}, K[1] = {10.0};
    share_volume(1, 1.0, 2.0, vm, p, K);
    EXPECT_NEAR(vm[0], 0.5 + 0.5 * 1.0 / 10.0, 1e-15);
    const double tension[1] = {-1.0};
    share_volume(1, 2.0, 3.0, vm, tension, K);  // in tension: the void opens
    EXPECT_NEAR(vm[0], 0.55, 1e-15);
  }
}

}  // namespace
