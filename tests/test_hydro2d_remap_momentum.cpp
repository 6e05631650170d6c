// The node momentum of the 2D remap and DeBar's correction
// (driver_stub/hydro2d/remap/remap_momentum2d.hpp, remap_energy2d.hpp) on prescribed motions:
// a uniform velocity stays uniform with no loss; momentum (both components in planar
// geometry, the axial one in r-z, where radial momentum is not conserved) is conserved to
// round-off; internal + kinetic energy is conserved to round-off with the correction on, and
// without it the energy missing is the counted loss; no node's loss is negative (donor cell by
// construction, second order by the safeguard).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "driver_stub/hydro2d/remap/remap_momentum2d.hpp"
#include "test_hydro2d_remap_support.hpp"

namespace {

using ver::hydro2d::Geometry;
using ver::hydro2d::State2d;
namespace t = ver::hydro2d::testing;

struct Totals {
  double pr = 0.0, pz = 0.0, p_abs = 0.0, internal = 0.0, kinetic = 0.0;
};

Totals totals(const State2d& s) {
  Totals out;
  std::vector<double> M(s.mesh.nodes());
  ver::hydro2d::remap_node_masses(s, M);
  for (int n = 0; n < s.mesh.nodes(); ++n) {
    out.pr += M[n] * s.ur[n];
    out.pz += M[n] * s.uz[n];
    out.p_abs += M[n] * (std::abs(s.ur[n]) + std::abs(s.uz[n]));
    out.kinetic += 0.5 * M[n] * (s.ur[n] * s.ur[n] + s.uz[n] * s.uz[n]);
  }
  for (const auto& f : s.mats)
    for (int c = 0; c < s.mesh.cells(); ++c) out.internal += f.mass[c] * f.e[c];
  return out;
}

/// Two materials in smooth fractions, random densities and energies, a random velocity field
/// (smooth plus noise) that moved the interior nodes (the edges fixed: nothing crosses them),
/// each material's Lagrangian volume its fraction of the moved cell.
State2d random_state(Geometry g, unsigned seed, double noise) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  std::vector<ver::hydro::Material> materials(2);
  const int n = 14;
  State2d s = t::make_state(g, 0.0, 1.0, n, 0.0, 1.0, n, materials);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int c = s.mesh.cell(i, j);
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const double f0 = std::clamp(2.5 * (x + 0.5 * y) - 1.0, 0.0, 1.0);
      for (int k = 0; k < 2; ++k) {
        auto& m = s.mats[k];
        m.vol[c] = (k == 0 ? f0 : 1.0 - f0) * s.mesh.cell_volume(i, j);
        if (!(m.vol[c] > 0.0)) continue;
        m.rho[c] = (k == 0 ? 8.0 : 1.0) * (1.0 + 0.2 * unit(rng));
        m.mass[c] = m.rho[c] * m.vol[c];
        m.e[c] = 1e9 * (1.0 + unit(rng));
      }
    }
  const double dt = 0.2 / n;  // |u| <= 1: at most 0.2 cells
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int k = s.mesh.node(i, j);
      const bool edge = i == 0 || j == 0 || i == n || j == n;
      const double x = s.mesh.r[i], y = s.mesh.z[j];
      s.ur[k] = edge ? 0.0 : 0.6 * std::sin(3.0 * y) + noise * sym(rng);
      s.uz[k] = edge ? 0.0 : 0.6 * std::cos(2.0 * x) + noise * sym(rng);
      s.r[k] += s.ur[k] * dt;
      s.z[k] += s.uz[k] * dt;
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int c = s.mesh.cell(i, j);
      const double ratio = ver::hydro2d::moved_cell_volume(s, i, j) / s.mesh.cell_volume(i, j);
      for (auto& m : s.mats) {
        if (!(m.vol[c] > 0.0)) continue;
        m.vol[c] *= ratio;
        m.rho[c] = m.mass[c] / m.vol[c];
      }
    }
  return s;
}

TEST(Hydro2dRemapMomentum, CornerSharesAreTheLagrangianStepsWeights) {
  // (2 r_n + r_o) / (6 (r_i + r_{i+1})): 1/6 and 1/3 on the axis, 1/4 far from it and in
  // planar geometry; two corners on each side add up to the cell
  const auto axi =
      ver::hydro2d::make_uniform_mesh(Geometry::kAxisymmetric, 0.0, 1.0, 4, 0.0, 1.0, 1);
  EXPECT_DOUBLE_EQ(ver::hydro2d::corner_share(axi, 0, false), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(ver::hydro2d::corner_share(axi, 0, true), 1.0 / 3.0);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(2.0 * (ver::hydro2d::corner_share(axi, i, false) +
                       ver::hydro2d::corner_share(axi, i, true)),
                1.0, 1e-15);
  const auto far =
      ver::hydro2d::make_uniform_mesh(Geometry::kAxisymmetric, 1e6, 1e6 + 1.0, 1, 0.0, 1.0, 1);
  EXPECT_NEAR(ver::hydro2d::corner_share(far, 0, false), 0.25, 1e-6);
  const auto planar = ver::hydro2d::make_uniform_mesh(Geometry::kPlanar, 0.0, 1.0, 2, 0.0, 1.0, 1);
  EXPECT_EQ(ver::hydro2d::corner_share(planar, 0, false), 0.25);
}

TEST(Hydro2dRemapMomentum, UniformVelocityStaysUniformWithoutLoss) {
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    const double ur = g == Geometry::kPlanar ? 1.0 : 0.0, uz = 0.7;
    std::vector<ver::hydro::Material> materials(2);
    State2d s = t::make_state(g, 0.0, 1.0, 16, 0.0, 1.0, 16, materials);
    std::vector<double> f(s.mesh.cells());
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
        f[s.mesh.cell(i, j)] = t::shape_fraction(s.mesh, i, j, t::disk(0.4, 0.5, 0.25), 0.0, 0.0);
    t::fill_two(s, f, 8.0, 1.0);
    for (long cycle : {0L, 1L}) {
      State2d run = s;
      run.cycle = cycle;
      t::move_uniformly(run, ur, uz, 0.4 / 16);
      const Totals before = totals(run);
      const auto report = ver::hydro2d::remap2d(run, materials, {});
      ASSERT_FALSE(report.failure.failed) << report.failure.reason;
      // every node keeps the velocity (the upstream edge's void leaves some nodes lighter)
      for (int n = 0; n < run.mesh.nodes(); ++n) {
        EXPECT_NEAR(run.ur[n], ur, 1e-13);
        EXPECT_NEAR(run.uz[n], uz, 1e-13);
      }
      EXPECT_NEAR(run.balance.remap_ke_loss, 0.0, 1e-13 * before.kinetic);
      EXPECT_NEAR(run.balance.remap_ke_returned, 0.0, 1e-13 * before.kinetic);
      EXPECT_GE(report.most_negative_loss, -1e-15 * before.kinetic);
    }
  }
}

TEST(Hydro2dRemapMomentum, MomentumAndTotalEnergyAreConserved) {
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric})
    for (const bool debar : {true, false}) {
      State2d s = random_state(g, 7, 0.3);
      std::vector<ver::hydro::Material> materials(2);
      const Totals before = totals(s);
      ver::hydro2d::Remap2dOptions options;
      options.vf_min = 0.0;
      options.debar = debar;
      const auto report = ver::hydro2d::remap2d(s, materials, options);
      ASSERT_FALSE(report.failure.failed) << report.failure.reason;
      const Totals after = totals(s);
      if (g == Geometry::kPlanar) {
        EXPECT_NEAR(after.pr, before.pr, 1e-14 * before.p_abs);
      }
      EXPECT_NEAR(after.pz, before.pz, 1e-14 * before.p_abs);
      const double e0 = before.internal + before.kinetic, e1 = after.internal + after.kinetic;
      const double loss = s.balance.remap_ke_loss;
      EXPECT_GT(loss, 1e-6 * before.kinetic);  // the noise is dissipated
      // the safeguard: no node gains kinetic energy (some dual faces fall back to donor cell)
      EXPECT_GE(report.most_negative_loss, -1e-15 * before.kinetic);
      EXPECT_GT(report.first_order_faces, 0);
      if (debar) {
        EXPECT_NEAR(e1, e0, 1e-14 * e0);
        EXPECT_NEAR(s.balance.remap_ke_returned, loss, 1e-12 * loss);
      } else {
        EXPECT_NEAR(e0 - e1, loss, 1e-14 * e0);
        EXPECT_EQ(s.balance.remap_ke_returned, 0.0);
      }
      std::printf(
          "[ ] %s, debar %s: kinetic energy lost %.4e of %.4e, most negative node loss "
          "%.3e, %ld dual faces set to donor cell\n",
          g == Geometry::kPlanar ? "planar" : "axisymmetric", debar ? "on" : "off", loss,
          before.kinetic, report.most_negative_loss, report.first_order_faces);
    }
}

TEST(Hydro2dRemapMomentum, DonorCellLossIsNonNegativeAtEveryNode) {
  // per sweep, a node's loss with donor-cell fluxes is 0.5 (M - Phi_out) / M' times the
  // mass-weighted spread of the velocities it mixes (the variance form of the 1D host's
  // 0.5 M Phi / M' (u - u_face)^2), >= 0 while no node sends out more than its mass
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric})
    for (const unsigned seed : {1u, 2u, 3u}) {
      State2d s = random_state(g, seed, 0.5);
      std::vector<ver::hydro::Material> materials(2);
      const Totals before = totals(s);
      ver::hydro2d::Remap2dOptions options;
      options.momentum_second_order = false;
      const auto report = ver::hydro2d::remap2d(s, materials, options);
      ASSERT_FALSE(report.failure.failed) << report.failure.reason;
      EXPECT_GE(report.most_negative_loss, -1e-15 * before.kinetic);
      const Totals after = totals(s);
      EXPECT_NEAR(after.internal + after.kinetic, before.internal + before.kinetic,
                  1e-14 * (before.internal + before.kinetic));
    }
}

}  // namespace
