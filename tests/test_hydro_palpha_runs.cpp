// The P-alpha comparator in host runs (Lagrangian, small meshes): the Hugoniot from the runs
// against the Hugoniot constructed directly from the model (p_alpha_hugoniot.hpp) within 2 %,
// full compaction above Ps, and the release behind a free surface along the elastic path.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/materials/p_alpha_hugoniot.hpp"
#include "driver_stub/hydro/materials/p_alpha_material.hpp"
#include "driver_stub/hydro/output/restart.hpp"
#include "test_hydro_support.hpp"

namespace {

using namespace ver::hydro;

constexpr double kPe = 1e7, kPs = 1.25e10;

/// A sand slab [0, 1] cm moving at -u onto a wall at x = 0 (P-alpha, no strength).
std::string impact_deck(double u, double tstop, int cells) {
  return fmt::format(
      "control\n tstop = {}  mode = lagrangian\nendcontrol\n"
      "mesh\n x0 = 0.0  x1 = 1.0  cells = {}\nendmesh\n"
      "eos\n mat1 palpha SAND PE = {} PS = {} N = 2 CE = 2.0e5\nendeos\n"
      "diatom\n package sand\n  material 1  x 0.0 1.0  density 0.4  velocity {}\n endpackage\n"
      "enddiatom\nboundary\n left wall\n right free\nendboundary\n",
      tstop, cells, kPe, kPs, -u);
}

struct Layer {
  double rho = 0.0, p = 0.0, alpha = 0.0, alpha_min = 0.0, alpha_max = 0.0;
  int cells = 0;
};

/// The shocked layer from the wall to the front (p above half its maximum), without the five
/// cells next to the wall (wall heating) and the 15 % next to the front: mean density (mass
/// over thickness), mean pressure (volume-weighted: the compacted layer rings about the jump
/// state), mean distension (volume over solid volume) and the alpha range.
Layer shocked_layer(const Hydro& h) {
  const MaterialField& f = h.state.mats[0];
  const int n = h.state.cells;
  const double pmax = *std::max_element(f.p.begin(), f.p.begin() + n);
  int front = 0;
  while (front < n && f.p[front] > 0.5 * pmax) ++front;
  const int first = 5, last = front - static_cast<int>(0.15 * front);
  Layer l;
  double mass = 0.0, vol = 0.0, pv = 0.0, solid = 0.0;
  l.alpha_min = 1e300;
  for (int j = first; j < last; ++j) {
    const double phi = f.xv[static_cast<std::size_t>(f.nxv) * j];
    mass += f.mass[j];
    vol += f.vol[j];
    pv += f.p[j] * f.vol[j];
    solid += phi * f.vol[j];
    const double alpha = 1.0 / phi;
    l.alpha_min = std::min(l.alpha_min, alpha);
    l.alpha_max = std::max(l.alpha_max, alpha);
  }
  l.cells = last - first;
  l.rho = mass / vol;
  l.p = pv / vol;
  l.alpha = vol / solid;
  return l;
}

class HydroPAlphaHugoniot : public ::testing::TestWithParam<double> {};

TEST_P(HydroPAlphaHugoniot, RunsMatchTheDirectConstructionWithinTwoPercent) {
  const double u = GetParam();
  Hydro probe = ver::test::make(impact_deck(u, 1e-6, 100));
  const PAlpha& pa = p_alpha_of(*probe.materials[0].model)->model;
  const PAlphaHugoniotPoint direct = p_alpha_hugoniot_at_velocity(pa, 0.0, u);
  ASSERT_TRUE(direct.ok);
  const double t = 0.6 / direct.us;  // the shock has crossed 60 % of the sand's mass
  Hydro h = ver::test::make(impact_deck(u, t, 100));
  ver::test::run_to(h, t);
  const Layer l = shocked_layer(h);
  ASSERT_GT(l.cells, 30);
  const std::string what = fmt::format(
      "u = {} km/s: run rho {:.4f} p {:.4f} GPa alpha {:.4f} [{:.4f}, {:.4f}]; direct "
      "rho {:.4f} p {:.4f} GPa alpha {:.4f}",
      u / 1e5, l.rho, l.p / 1e10, l.alpha, l.alpha_min, l.alpha_max, direct.rho, direct.p / 1e10,
      direct.alpha);
  std::cout << what << "\n";
  EXPECT_NEAR(l.rho, direct.rho, 0.02 * direct.rho) << what;
  EXPECT_NEAR(l.p, direct.p, 0.02 * direct.p) << what;
  EXPECT_NEAR(l.alpha, direct.alpha, 0.02 * direct.alpha) << what;
  // (the energy balance of a start against a wall carries the host's start-up error at the
  // wall, which falls as 1/cells for every material; the symmetric impact below checks it)
  EXPECT_LT(std::abs(balance(h).mass_error), 1e-12);
  if (direct.p > kPs) {  // full compaction above Ps: no porosity left anywhere in the layer
    EXPECT_EQ(l.alpha_max, 1.0);
  } else {
    EXPECT_GT(l.alpha_min, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Velocities, HydroPAlphaHugoniot,
                         ::testing::Values(0.5e5, 1.0e5, 2.0e5, 4.0e5), [](const auto& param_info) {
                           return fmt::format("u{}cms", static_cast<int>(param_info.param));
                         });

TEST(HydroPAlphaRuns, SymmetricImpactConservesEnergyAndMomentum) {
  for (const double u : {1e5, 4e5}) {
    const std::string text = fmt::format(
        "control\n tstop = 2e-6  mode = lagrangian\nendcontrol\n"
        "mesh\n x0 = -1.0  x1 = 1.0  cells = 200\nendmesh\n"
        "eos\n mat1 palpha SAND PE = 1e7 PS = 1.25e10 N = 2 CE = 2.0e5\nendeos\n"
        "epdata\n matep 1 VM sand\nendepdata\n"
        "diatom\n package a\n  material 1  x -1.0 0.0  density 0.4  velocity {}\n endpackage\n"
        " package b\n  material 1  x 0.0 1.0  density 0.4  velocity {}\n endpackage\nenddiatom\n"
        "boundary\n left free\n right free\nendboundary\n",
        u, -u);
    Hydro h = ver::test::make(text);
    ver::test::run_to(h, 2e-6);
    const BalanceReport b = balance(h);
    EXPECT_LT(std::abs(b.energy_error), 1e-4) << u;
    EXPECT_LT(std::abs(b.mass_error), 1e-12) << u;
    EXPECT_NEAR(h.state.u[100], 0.0, 1e-9 * u) << u;  // the contact stays at rest
  }
}

TEST(HydroPAlphaRuns, RestartIsBitForBitWithTheDistension) {
  // Eulerian, copper on P-alpha sand: the dump carries alpha (PHIS) like any extra variable
  const std::string text =
      "control\n tstop = 4e-6  mode = eulerian\nendcontrol\n"
      "mesh\n x0 = 0.0  x1 = 2.0  cells = 200\nendmesh\n"
      "eos\n mat1 mgrun copper\n mat2 palpha SAND PE = 1e7 PS = 1.25e10 N = 2 CE = 2.0e5\n"
      "endeos\nepdata\n matep 1 sg copper\n matep 2 VM sand\nendepdata\n"
      "diatom\n package flyer\n  material 1  x 0.0 0.5  density 8.93  velocity 1e5\n endpackage\n"
      " package sand\n  material 2  x 0.5 2.0  density 0.4\n endpackage\nenddiatom\n"
      "boundary\n left free\n right free\nendboundary\n";
  const auto dump = std::filesystem::temp_directory_path() / "palpha_restart_test.dump";
  Hydro a = ver::test::make(text);
  ver::test::run_to(a, 2e-6);
  write_dump(a, RunBook{}, dump);
  ver::test::run_to(a, 4e-6);
  Hydro b = ver::test::make(text);
  RunBook book;
  read_dump(b, book, dump);
  ver::test::run_to(b, 4e-6);
  std::filesystem::remove(dump);
  ASSERT_EQ(a.state.cycle, b.state.cycle);
  for (int k = 0; k < 2; ++k) {
    const MaterialField &fa = a.state.mats[k], &fb = b.state.mats[k];
    for (const auto& [x, y] : {std::pair{&fa.rho, &fb.rho}, std::pair{&fa.e, &fb.e},
                               std::pair{&fa.p, &fb.p}, std::pair{&fa.xv, &fb.xv}}) {
      ASSERT_EQ(x->size(), y->size());
      EXPECT_EQ(std::memcmp(x->data(), y->data(), x->size() * sizeof(double)), 0) << k;
    }
  }
  // and the sand has compacted
  double phi_max = 0.0;
  for (int j = 0; j < 200; ++j) phi_max = std::max(phi_max, a.state.mats[1].xv[j]);
  EXPECT_GT(1.0 / phi_max, 1.0);
  EXPECT_LT(1.0 / phi_max, 0.5 * 6.625);
}

TEST(HydroPAlphaRuns, ReleaseFromTheFreeSurfaceIsElastic) {
  const double u = 0.5e5;
  Hydro probe = ver::test::make(impact_deck(u, 1e-6, 100));
  const PAlpha& pa = p_alpha_of(*probe.materials[0].model)->model;
  const PAlphaHugoniotPoint direct = p_alpha_hugoniot_at_velocity(pa, 0.0, u);
  ASSERT_TRUE(direct.ok);
  // the shock reaches the free end at 1 / Us; the release then runs back into the layer
  const double t_arrive = 1.0 / direct.us, t_end = t_arrive + 1.5e-6;
  Hydro h = ver::test::make(impact_deck(u, t_end, 100));
  const int n = h.state.cells;
  std::vector<double> p_peak(n, 0.0), a_peak(n, pa.alpha0());
  const MaterialField& f = h.state.mats[0];
  for (double t = 0.0; t < t_end;) {
    t = std::min(t + 2e-8, t_end);
    ver::test::run_to(h, t);
    for (int j = 0; j < n; ++j)
      if (f.p[j] > p_peak[j]) {
        p_peak[j] = f.p[j];
        a_peak[j] = 1.0 / f.xv[j];
      }
  }
  int released = 0;
  for (int j = 0; j < n; ++j) {
    const double alpha = 1.0 / f.xv[j];
    if (!(p_peak[j] > 0.5 * direct.p && f.p[j] < 0.2 * p_peak[j])) continue;
    ++released;
    // the elastic path from the peak to the current pressure (RK4 in p)
    const int steps = 2000;
    const double dp = (f.p[j] - p_peak[j]) / steps;
    double a = a_peak[j];
    for (int i = 0; i < steps; ++i) {
      const double k1 = pa.elastic_slope(a), k2 = pa.elastic_slope(a + 0.5 * dp * k1);
      const double k3 = pa.elastic_slope(a + 0.5 * dp * k2), k4 = pa.elastic_slope(a + dp * k3);
      a += dp / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_GE(alpha, a_peak[j] - 1e-9) << j;  // no compaction on release
    EXPECT_NEAR(alpha - a_peak[j], a - a_peak[j], 0.2 * (a - a_peak[j]) + 1e-4) << j;
    EXPECT_LT(alpha, 1.1 * a_peak[j]) << j;  // the pores do not reopen to alpha0
  }
  EXPECT_GT(released, 5);
}

}  // namespace
