// The mesh's edges in the 2D remap (Remap2dOptions::edges): a uniform translation with the
// same state flowing in (inflow) or copied from the edge cell (transmissive) leaves every cell
// and node unchanged to round-off, what enters equals what leaves, nothing crosses the axis;
// with every edge node moving, mass and total energy balance with the counted inflow and
// outflow to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "driver_stub/hydro2d/remap/remap_momentum2d.hpp"
#include "test_hydro2d_remap_support.hpp"

namespace {

using ver::hydro::BoundaryKind;
using ver::hydro2d::Geometry;
using ver::hydro2d::State2d;
namespace t = ver::hydro2d::testing;

constexpr double kRho = 2.5, kE = 3e9;

std::vector<ver::hydro::Material> one_material() {
  std::vector<ver::hydro::Material> m(1);
  m[0].vars = {{"mass-weighted", "XM", ver::hydro::Advect::kMass, 1, 0.0},
               {"volume-weighted", "XV", ver::hydro::Advect::kVolume, 1, 0.0}};
  return m;
}

State2d uniform(Geometry g, const std::vector<ver::hydro::Material>& materials, double dev) {
  State2d s = t::make_state(g, 0.0, 1.0, 10, 0.0, 1.0, 10, materials);
  auto& f = s.mats[0];
  for (int c = 0; c < s.mesh.cells(); ++c) {
    f.vol[c] = s.mesh.cell_volume(c % 10, c / 10);
    f.rho[c] = kRho;
    f.mass[c] = kRho * f.vol[c];
    f.e[c] = kE;
    f.s[6 * c] = dev;
    f.s[6 * c + 1] = -dev;
    f.xv[2 * c] = 0.1;
    f.xv[2 * c + 1] = 0.2;
  }
  return s;
}

struct Sums {
  double mass = 0.0, energy = 0.0;
};

Sums sums(const State2d& s) {
  Sums out;
  std::vector<double> M(s.mesh.nodes());
  ver::hydro2d::remap_node_masses(s, M);
  for (int n = 0; n < s.mesh.nodes(); ++n)
    out.energy += 0.5 * M[n] * (s.ur[n] * s.ur[n] + s.uz[n] * s.uz[n]);
  for (const auto& f : s.mats)
    for (int c = 0; c < s.mesh.cells(); ++c) {
      out.mass += f.mass[c];
      out.energy += f.mass[c] * f.e[c];
    }
  return out;
}

void unchanged_by_translation(Geometry g, double ur, double uz, BoundaryKind upstream) {
  const auto materials = one_material();
  const double dev = upstream == BoundaryKind::kInflow ? 0.0 : 1e8;  // an inflow has none
  const State2d s = uniform(g, materials, dev);
  ver::hydro2d::Remap2dOptions options;
  for (auto& side : options.edges) side.kind = BoundaryKind::kTransmissive;
  for (const int e : {0, 2}) {  // r = r0 and z = z0: upstream
    auto& side = options.edges[e];
    side.kind = upstream;
    side.material = 0;
    side.rho = kRho;
    side.e = kE;
    side.xv = {0.1, 0.2};
    side.u_ext = e == 0 ? ur : uz;
  }
  for (const long cycle : {0L, 1L}) {
    State2d run = s;
    run.cycle = cycle;
    t::move_uniformly(run, ur, uz, 0.03);
    const Sums before = sums(run);
    const auto report = ver::hydro2d::remap2d(run, materials, options);
    ASSERT_FALSE(report.failure.failed) << report.failure.reason;
    const auto& f = run.mats[0];
    for (int c = 0; c < run.mesh.cells(); ++c) {
      const double v = run.mesh.cell_volume(c % 10, c / 10);
      EXPECT_NEAR(f.vol[c], v, 1e-13 * v) << c;
      EXPECT_NEAR(f.rho[c], kRho, 1e-13 * kRho) << c;
      EXPECT_NEAR(f.e[c], kE, 1e-13 * kE) << c;
      EXPECT_NEAR(f.s[6 * c], dev, 1e-13 * 1e8);
      EXPECT_NEAR(f.xv[2 * c], 0.1, 1e-14);
      EXPECT_NEAR(f.xv[2 * c + 1], 0.2, 1e-14);
    }
    for (int n = 0; n < run.mesh.nodes(); ++n) {
      EXPECT_NEAR(run.ur[n], ur, 1e-13);
      EXPECT_NEAR(run.uz[n], uz, 1e-13);
    }
    const auto& b = run.balance;
    EXPECT_GT(b.mass_in, 0.0);
    EXPECT_NEAR(b.mass_in, b.mass_out, 1e-13 * b.mass_in);
    const Sums after = sums(run);
    EXPECT_NEAR(after.energy, before.energy + b.energy_in - b.energy_out, 1e-13 * before.energy);
    EXPECT_NEAR(b.remap_ke_loss, 0.0, 1e-12 * before.energy);
  }
}

TEST(Hydro2dRemapEdges, InflowOfTheSameStateKeepsAUniformTranslation) {
  unchanged_by_translation(Geometry::kPlanar, 1.0, 0.7, BoundaryKind::kInflow);
  unchanged_by_translation(Geometry::kAxisymmetric, 0.0, 1.0, BoundaryKind::kInflow);
}

TEST(Hydro2dRemapEdges, TransmissiveEdgesKeepAUniformTranslation) {
  unchanged_by_translation(Geometry::kPlanar, -1.0, 0.7, BoundaryKind::kTransmissive);
  unchanged_by_translation(Geometry::kAxisymmetric, 0.0, -1.0, BoundaryKind::kTransmissive);
}

TEST(Hydro2dRemapEdges, MovingEdgesBalanceMassAndEnergy) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> sym(-1.0, 1.0);
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    const auto materials = one_material();
    State2d s = uniform(g, materials, 1e8);
    for (int c = 0; c < s.mesh.cells(); ++c) {  // a non-uniform density and energy
      auto& f = s.mats[0];
      f.rho[c] *= 1.0 + 0.3 * sym(rng);
      f.mass[c] = f.rho[c] * f.vol[c];
      f.e[c] *= 1.0 + 0.3 * sym(rng);
    }
    ver::hydro2d::Remap2dOptions options;
    for (auto& side : options.edges) side.kind = BoundaryKind::kTransmissive;
    const double dt = 0.02;
    for (int n = 0; n < s.mesh.nodes(); ++n) {
      const bool axis = g == Geometry::kAxisymmetric && n % 11 == 0;
      s.ur[n] = axis ? 0.0 : sym(rng);
      s.uz[n] = sym(rng);
      s.r[n] += s.ur[n] * dt;
      s.z[n] += s.uz[n] * dt;
    }
    for (int c = 0; c < s.mesh.cells(); ++c) {
      auto& f = s.mats[0];
      f.vol[c] = ver::hydro2d::moved_cell_volume(s, c % 10, c / 10);
      f.rho[c] = f.mass[c] / f.vol[c];
    }
    const Sums before = sums(s);
    const auto report = ver::hydro2d::remap2d(s, materials, options);
    ASSERT_FALSE(report.failure.failed) << report.failure.reason;
    const Sums after = sums(s);
    const auto& b = s.balance;
    EXPECT_GT(b.mass_in, 0.0);
    EXPECT_GT(b.mass_out, 0.0);
    EXPECT_NEAR(after.mass, before.mass + b.mass_in - b.mass_out, 1e-14 * before.mass);
    EXPECT_NEAR(after.energy, before.energy + b.energy_in - b.energy_out, 1e-14 * before.energy);
    EXPECT_GE(report.most_negative_loss, -1e-15 * before.energy);
    if (g == Geometry::kAxisymmetric) {  // no flux through the axis: its nodes' ur stays 0
      for (int j = 0; j <= 10; ++j) EXPECT_EQ(s.ur[s.mesh.node(0, j)], 0.0);
    }
  }
}

TEST(Hydro2dRemapEdges, ImplosionOfTwoMaterialsTowardsTheAxisBalances) {
  // u = (-0.5 r, 0.3 (z - 0.5)): compression towards the axis, expansion along it, mass
  // entering through r = 1 and leaving through z = 0 and z = 1 (transmissive); a light core
  // r < 0.45 in a dense shell, 20 cycles: mass and total energy balance with the edges' flows,
  // volume fractions stay in [0, 1]
  std::vector<ver::hydro::Material> materials(2);
  const int n = 20;
  State2d s = t::make_state(Geometry::kAxisymmetric, 0.0, 1.0, n, 0.0, 1.0, n, materials);
  const std::vector<ver::hydro2d::Point> core{{-1.0, -1.0}, {0.45, -1.0}, {0.45, 2.0}, {-1.0, 2.0}};
  std::vector<double> f(s.mesh.cells());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      f[s.mesh.cell(i, j)] = t::shape_fraction(s.mesh, i, j, core, 0.0, 0.0);
  t::fill_two(s, f, 1.0, 8.0);
  ver::hydro2d::Remap2dOptions options;
  for (auto& side : options.edges) side.kind = BoundaryKind::kTransmissive;
  const double dt = 0.3 / n;
  double worst_mass = 0.0, worst_energy = 0.0, f_max = 0.0;
  long cuts = 0;
  for (int cycle = 0; cycle < 20; ++cycle) {
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const int k = s.mesh.node(i, j);
        s.ur[k] = -0.5 * s.mesh.r[i];
        s.uz[k] = 0.3 * (s.mesh.z[j] - 0.5);
        s.r[k] = s.mesh.r[i] + s.ur[k] * dt;
        s.z[k] = s.mesh.z[j] + s.uz[k] * dt;
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {  // each material keeps its fraction of the moved cell
        const int c = s.mesh.cell(i, j);
        const double ratio = ver::hydro2d::moved_cell_volume(s, i, j) / s.mesh.cell_volume(i, j);
        for (auto& m : s.mats) {
          if (!(m.vol[c] > 0.0)) continue;
          m.vol[c] *= ratio;
          m.rho[c] = m.mass[c] / m.vol[c];
        }
      }
    const Sums before = sums(s);
    const auto b0 = s.balance;
    const auto report = ver::hydro2d::remap2d(s, materials, options);
    ASSERT_FALSE(report.failure.failed) << report.failure.reason;
    EXPECT_EQ(report.cut_failures, 0);
    EXPECT_GE(report.most_negative_loss, -1e-15 * before.energy);
    cuts += report.cuts;
    const Sums after = sums(s);
    const auto& b = s.balance;
    const double in_m = b.mass_in - b0.mass_in, out_m = b.mass_out - b0.mass_out;
    const double in_e = b.energy_in - b0.energy_in, out_e = b.energy_out - b0.energy_out;
    const double removed_m = b.mass_removed - b0.mass_removed;
    const double removed_e = b.energy_removed - b0.energy_removed;
    worst_mass = std::max(
        worst_mass, std::abs(after.mass - (before.mass + in_m - out_m - removed_m)) / before.mass);
    worst_energy =
        std::max(worst_energy, std::abs(after.energy - (before.energy + in_e - out_e - removed_e)) /
                                   before.energy);
    for (int c = 0; c < s.mesh.cells(); ++c) {
      const double v = s.mesh.cell_volume(c % n, c / n);
      const double filled = (s.mats[0].vol[c] + s.mats[1].vol[c]) / v;
      f_max = std::max(f_max, filled);
      EXPECT_GE(s.mats[0].vol[c], 0.0);
      EXPECT_GE(s.mats[1].vol[c], 0.0);
    }
    ++s.cycle;
  }
  EXPECT_LT(worst_mass, 1e-14);
  EXPECT_LT(worst_energy, 1e-14);
  EXPECT_LT(f_max, 1.0 + 1e-12);
  EXPECT_GT(cuts, 200);
  std::printf(
      "[ ] implosion, 20 cycles: %ld cuts, mass balance %.1e, energy balance %.1e per "
      "cycle at most\n",
      cuts, worst_mass, worst_energy);
}

}  // namespace
