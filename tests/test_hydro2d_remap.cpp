// The 2D remap of the materials (driver_stub/hydro2d/remap/remap2d.hpp) on prescribed motions
// built directly as State2d: the swept volumes close every moved cell exactly; a uniform
// translation of a uniform state leaves it unchanged to round-off; a disk (and a square) of
// one material in another translated in both geometries conserves every material's volume and
// mass to round-off, keeps the volume fractions in [0, 1], and its shape error (L1 of the
// fraction against the exactly translated shape) falls with resolution; random motions of
// three materials and void conserve volume and mass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "test_hydro2d_remap_support.hpp"

namespace {

using ver::hydro2d::Geometry;
using ver::hydro2d::State2d;
namespace t = ver::hydro2d::testing;

std::vector<ver::hydro::Material> two_materials() {
  std::vector<ver::hydro::Material> m(2);
  m[0].name = "disk";
  m[1].name = "background";
  return m;
}

TEST(Hydro2dRemap, SweptVolumesCloseEveryMovedCell) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    auto materials = two_materials();
    State2d s = t::make_state(g, 0.0, 2.0, 8, -1.0, 1.0, 6, materials);
    const double h = 0.25;
    for (int n = 0; n < s.mesh.nodes(); ++n) {
      const int i = n % (s.mesh.nr + 1);
      if (i > 0) s.r[n] += h * jitter(rng);  // the axis nodes stay on the axis
      s.z[n] += h * jitter(rng);
    }
    ver::hydro2d::Remap2dWork w(s, materials);
    ver::hydro2d::swept_volumes(s, w);
    for (int j = 0; j < s.mesh.nz; ++j)
      for (int i = 0; i < s.mesh.nr; ++i) {
        const double v = ver::hydro2d::moved_cell_volume(s, i, j);
        EXPECT_NEAR(w.v_cur[s.mesh.cell(i, j)], v, 1e-14 * s.mesh.cell_volume(i, j) * 10);
      }
    for (int j = 0; j < s.mesh.nz; ++j) EXPECT_EQ(w.dv_r[j * (s.mesh.nr + 1)], 0.0);  // the axis
  }
}

/// One step of a uniform translation of a uniform state: every cell the upstream edge's void
/// does not reach keeps its state to round-off.
void uniform_translation(Geometry g, double r0, double ur, double uz) {
  std::vector<ver::hydro::Material> materials(1);
  materials[0].vars = {{"mass-weighted", "XM", ver::hydro::Advect::kMass, 1, 0.0},
                       {"volume-weighted", "XV", ver::hydro::Advect::kVolume, 1, 0.0},
                       {"kept", "XN", ver::hydro::Advect::kNone, 1, 0.0}};
  State2d s = t::make_state(g, r0, r0 + 1.0, 10, 0.0, 1.0, 10, materials);
  auto& f = s.mats[0];
  const double dev[6] = {1e8, -2e8, 1e8, 3e7, 0.0, -1e7};
  for (int c = 0; c < s.mesh.cells(); ++c) {
    const int i = c % s.mesh.nr, j = c / s.mesh.nr;
    f.vol[c] = s.mesh.cell_volume(i, j);
    f.rho[c] = 2.5;
    f.mass[c] = 2.5 * f.vol[c];
    f.e[c] = 3e9;
    for (int k = 0; k < 6; ++k) f.s[6 * c + k] = dev[k];
    for (int r = 0; r < 3; ++r) f.xv[3 * c + r] = 0.1 * (r + 1);
  }
  for (const long cycle : {0L, 1L}) {  // both sweep orders
    State2d run = s;
    run.cycle = cycle;
    t::move_uniformly(run, ur, uz, 0.04);
    const auto report = ver::hydro2d::remap2d(run, materials, {});
    ASSERT_FALSE(report.failure.failed) << report.failure.reason;
    const auto& g2 = run.mats[0];
    for (int j = 0; j < s.mesh.nz; ++j)
      for (int i = 0; i < s.mesh.nr; ++i) {
        if ((ur > 0.0 && i == 0) || (uz > 0.0 && j == 0)) continue;
        const int c = s.mesh.cell(i, j);
        const double v = s.mesh.cell_volume(i, j);
        EXPECT_NEAR(g2.vol[c], v, 1e-13 * v) << i << " " << j;
        EXPECT_NEAR(g2.rho[c], 2.5, 1e-13 * 2.5);
        EXPECT_NEAR(g2.e[c], 3e9, 1e-13 * 3e9);
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(g2.s[6 * c + k], dev[k], 1e-13 * 2e8);
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(g2.xv[3 * c + r], 0.1 * (r + 1), 1e-14);
      }
    for (int n = 0; n < s.mesh.nodes(); ++n) {  // the nodes are back on the fixed mesh
      EXPECT_EQ(run.r[n], s.r[n]);
      EXPECT_EQ(run.z[n], s.z[n]);
    }
  }
}

TEST(Hydro2dRemap, UniformTranslationOfAUniformStateLeavesItUnchanged) {
  uniform_translation(Geometry::kPlanar, 0.0, 1.0, 0.7);
  uniform_translation(Geometry::kAxisymmetric, 0.0, 0.0, 1.0);  // along the axis
}

struct Translation {
  double l1 = 0.0;          // shape error: sum |f - f_exact| V / the shape's volume
  double vol_drift = 0.0;   // max over steps of |sum vol_0 after - before| / sum vol_0
  double mass_drift = 0.0;  // the same for the masses of both materials
  double f_min = 1.0, f_max = 0.0;
};

/// Translates a convex shape of material 0 in material 1 by (ur, uz) t_end at CFL 0.4.
Translation translate(Geometry g, double r0, int cells,
                      const std::vector<ver::hydro2d::Point>& shape, double ur, double uz,
                      double t_end, bool lvira) {
  auto materials = two_materials();
  State2d s = t::make_state(g, r0, r0 + 1.0, cells, 0.0, 1.0, cells, materials);
  std::vector<double> f(s.mesh.cells());
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i)
      f[s.mesh.cell(i, j)] = t::shape_fraction(s.mesh, i, j, shape, 0.0, 0.0);
  t::fill_two(s, f, 8.0, 1.0);
  const double h = 1.0 / cells;
  const int steps =
      static_cast<int>(std::ceil(std::max(std::abs(ur), std::abs(uz)) * t_end / (0.4 * h)));
  const double dt = t_end / steps;
  Translation out;
  for (int step = 0; step < steps; ++step) {
    t::move_uniformly(s, ur, uz, dt);
    const double vol0 = t::total(s.mats[0].vol);
    const double mass = t::total(s.mats[0].mass) + t::total(s.mats[1].mass);
    const double out_before = s.balance.mass_out;
    ver::hydro2d::Remap2dOptions options;
    options.vf_min = 0.0;  // no sliver removed: conservation to round-off
    options.lvira = lvira;
    const auto report = ver::hydro2d::remap2d(s, materials, options);
    EXPECT_FALSE(report.failure.failed) << report.failure.reason;
    EXPECT_EQ(report.cut_failures, 0);
    const double mass_after =
        t::total(s.mats[0].mass) + t::total(s.mats[1].mass) + s.balance.mass_out - out_before;
    out.vol_drift = std::max(out.vol_drift, std::abs(t::total(s.mats[0].vol) - vol0) / vol0);
    out.mass_drift = std::max(out.mass_drift, std::abs(mass_after - mass) / mass);
    ++s.cycle;
  }
  double err = 0.0, shape_vol = 0.0;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const int c = s.mesh.cell(i, j);
      const double v = s.mesh.cell_volume(i, j);
      const double fc = s.mats[0].vol[c] / v;
      const double exact = t::shape_fraction(s.mesh, i, j, shape, ur * t_end, uz * t_end);
      err += std::abs(fc - exact) * v;
      shape_vol += exact * v;
      for (const auto& m : s.mats) {
        out.f_min = std::min(out.f_min, m.vol[c] / v);
        out.f_max = std::max(out.f_max, m.vol[c] / v);
      }
    }
  out.l1 = err / shape_vol;
  return out;
}

void converges(Geometry g, double r0, const std::vector<ver::hydro2d::Point>& shape, double ur,
               double uz, const char* name, bool lvira = false, double factor = 0.9) {
  double previous = 0.0, coarsest = 0.0;
  for (const int cells : {20, 40, 80}) {
    const Translation tr = translate(g, r0, cells, shape, ur, uz, 0.3, lvira);
    const double order = previous > 0.0 ? std::log2(previous / tr.l1) : 0.0;
    std::printf(
        "[ ] %s, %d x %d cells: shape L1 %.4f (order %.2f), volume drift %.1e, mass "
        "drift %.1e, fractions in [%.3g, 1 + %.1e]\n",
        name, cells, cells, tr.l1, order, tr.vol_drift, tr.mass_drift, tr.f_min, tr.f_max - 1.0);
    EXPECT_LT(tr.vol_drift, 1e-13);
    EXPECT_LT(tr.mass_drift, 1e-13);
    EXPECT_GE(tr.f_min, 0.0);
    EXPECT_LT(tr.f_max, 1.0 + 1e-12);
    if (previous == 0.0) coarsest = tr.l1;
    previous = tr.l1;
  }
  EXPECT_LT(previous, factor * coarsest) << name << ": 80 x 80 against 20 x 20 cells";
}

TEST(Hydro2dRemap, DiskTranslatedDiagonallyInPlanarGeometry) {
  converges(Geometry::kPlanar, 0.0, t::disk(0.3, 0.3, 0.15), 1.0, 0.8, "planar disk, diagonal");
}

TEST(Hydro2dRemap, DiskTranslatedDiagonallyWithLviraNormals) {
  // Youngs' normal is the diagonal disk's error (DiskTranslatedDiagonallyInPlanarGeometry):
  // with LVIRA's the error falls at second order from 40 to 80 cells (about 8 s of CPU; the
  // torus off the axis behaves alike: 0.0245, 0.0048, 0.0013, docs/host2d.md)
  converges(Geometry::kPlanar, 0.0, t::disk(0.3, 0.3, 0.15), 1.0, 0.8, "planar disk, LVIRA", true,
            0.25);
}

TEST(Hydro2dRemap, SquareTranslatedDiagonallyInPlanarGeometry) {
  const std::vector<ver::hydro2d::Point> square{{0.2, 0.2}, {0.45, 0.2}, {0.45, 0.45}, {0.2, 0.45}};
  converges(Geometry::kPlanar, 0.0, square, 1.0, 0.8, "planar square, diagonal");
}

TEST(Hydro2dRemap, SphereOnTheAxisTranslatedAlongIt) {
  // a disk centred on the axis is a sphere: half of it lies in r >= 0
  converges(Geometry::kAxisymmetric, 0.0, t::disk(0.0, 0.3, 0.2), 0.0, 1.0,
            "axisymmetric sphere on the axis, along z");
}

TEST(Hydro2dRemap, TorusTranslatedDiagonallyOffTheAxis) {
  converges(Geometry::kAxisymmetric, 0.2, t::disk(0.5, 0.3, 0.15), 1.0, 0.8,
            "axisymmetric torus, diagonal, r in [0.2, 1.2]");
}

TEST(Hydro2dRemap, StraightLineAtFortyFiveDegreesIsTranslatedExactly) {
  // Youngs' normal is exact for a 45 degree line on a uniform mesh, and each split sweep
  // translates a straight line exactly: two steps (both sweep orders) keep it to round-off in
  // the cells the edges' void does not reach
  auto materials = two_materials();
  const int n = 40;
  State2d s = t::make_state(Geometry::kPlanar, 0.0, 1.0, n, 0.0, 1.0, n, materials);
  const std::vector<ver::hydro2d::Point> half{
      {-5.0, -5.0}, {5.8, -5.0}, {-5.0, 5.8}};  // r + z <= 0.8
  std::vector<double> f(s.mesh.cells());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      f[s.mesh.cell(i, j)] = t::shape_fraction(s.mesh, i, j, half, 0.0, 0.0);
  t::fill_two(s, f, 8.0, 1.0);
  const double dt = 0.4 / n;
  for (int step = 0; step < 2; ++step) {
    t::move_uniformly(s, 1.0, 1.0, dt);
    ASSERT_FALSE(ver::hydro2d::remap2d(s, materials, {}).failure.failed);
    ++s.cycle;
  }
  int mixed = 0;
  for (int j = 6; j < n - 6; ++j)
    for (int i = 6; i < n - 6; ++i) {
      const double exact = t::shape_fraction(s.mesh, i, j, half, 2.0 * dt, 2.0 * dt);
      EXPECT_NEAR(s.mats[0].vol[s.mesh.cell(i, j)] / s.mesh.cell_volume(i, j), exact, 1e-13);
      if (exact > 0.0 && exact < 1.0) ++mixed;
    }
  EXPECT_GT(mixed, 40);
}

TEST(Hydro2dRemap, RandomMotionOfThreeMaterialsAndVoidConserves) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), jitter(-0.2, 0.2);
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    std::vector<ver::hydro::Material> materials(3);
    const int n = 12;
    State2d s = t::make_state(g, 0.0, 1.0, n, 0.0, 1.0, n, materials);
    // smooth fractions of three materials and void, random densities and energies
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int c = s.mesh.cell(i, j);
        const double x = (i + 0.5) / n, y = (j + 0.5) / n;
        double w[4] = {x * x, (1.0 - x) * y, 0.5 * (1.0 - y), 0.2 * x * y};
        const double sum = w[0] + w[1] + w[2] + w[3];
        for (int k = 0; k < 3; ++k) {
          auto& m = s.mats[k];
          m.vol[c] = w[k] / sum * s.mesh.cell_volume(i, j);
          m.rho[c] = 1.0 + k + unit(rng);
          m.mass[c] = m.rho[c] * m.vol[c];
          m.e[c] = 1e9 * (1.0 + unit(rng));
        }
      }
    double e_lo[3], e_hi[3];
    for (int k = 0; k < 3; ++k) {
      e_lo[k] = *std::min_element(s.mats[k].e.begin(), s.mats[k].e.end());
      e_hi[k] = *std::max_element(s.mats[k].e.begin(), s.mats[k].e.end());
    }
    // interior nodes moved by up to 0.2 cells (the edges fixed: nothing crosses them)
    const double h = 1.0 / n;
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i) {
        s.r[s.mesh.node(i, j)] += h * jitter(rng);
        s.z[s.mesh.node(i, j)] += h * jitter(rng);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int c = s.mesh.cell(i, j);
        const double ratio = ver::hydro2d::moved_cell_volume(s, i, j) / s.mesh.cell_volume(i, j);
        for (auto& m : s.mats) {
          m.vol[c] *= ratio;
          m.rho[c] = m.mass[c] / m.vol[c];
        }
      }
    double vol[3], mass[3];
    for (int k = 0; k < 3; ++k) {
      vol[k] = t::total(s.mats[k].vol);
      mass[k] = t::total(s.mats[k].mass);
    }
    ver::hydro2d::Remap2dOptions options;
    options.vf_min = 0.0;
    const auto report = ver::hydro2d::remap2d(s, materials, options);
    ASSERT_FALSE(report.failure.failed) << report.failure.reason;
    EXPECT_GT(report.cuts, 100);
    EXPECT_EQ(report.cut_failures, 0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(t::total(s.mats[k].vol), vol[k], 1e-14 * vol[k]);
      EXPECT_NEAR(t::total(s.mats[k].mass), mass[k], 1e-14 * mass[k]);
    }
    for (int c = 0; c < s.mesh.cells(); ++c) {
      const double v = s.mesh.cell_volume(c % n, c / n);
      double filled = 0.0;
      for (int k = 0; k < 3; ++k) {
        const auto& m = s.mats[k];
        EXPECT_GE(m.vol[c], 0.0);
        filled += m.vol[c];
        if (m.vol[c] > 0.0) {  // the energy is a mass-weighted mean of limited donor values
          EXPECT_GE(m.e[c], e_lo[k] * (1.0 - 1e-14));
          EXPECT_LE(m.e[c], e_hi[k] * (1.0 + 1e-14));
        }
      }
      EXPECT_LE(filled, v * (1.0 + 1e-12));
    }
    std::printf("[ ] %s: %ld cuts, at most %d iterations\n",
                g == Geometry::kPlanar ? "planar" : "axisymmetric", report.cuts,
                report.cut_iterations_max);
  }
}

}  // namespace
