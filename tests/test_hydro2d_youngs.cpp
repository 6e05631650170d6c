// Youngs' interface reconstruction in r-z volume (driver_stub/hydro2d/remap/youngs.hpp,
// onion_skin.hpp): the line constant cuts the target volume to 1e-12 relative for random
// normals and fractions from 1e-12 to 1 - 1e-12, next to the axis and far from it; known lines
// give their exact volumes; mirror images give mirrored lines; a linear fraction field gives
// its exact normal; the onion skin's parts add up.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "driver_stub/hydro2d/remap/lvira.hpp"
#include "driver_stub/hydro2d/remap/onion_skin.hpp"

namespace {

using ver::hydro2d::Geometry;
using ver::hydro2d::Line;
using ver::hydro2d::Polygon;

constexpr double kPi = std::numbers::pi;

/// The volume of the part of `cell` (r from r_origin) below the line, evaluated in coordinates
/// from the cell's vertex with the smallest (below) or largest n.p: an evaluation independent of
/// the solver's iterations.
double volume_below(Geometry g, const Polygon& cell, double r_origin, const Line& line) {
  int lo = 0;
  for (int k = 1; k < cell.n; ++k)
    if (line.nr * cell.v[k].r + line.nz * cell.v[k].z <
        line.nr * cell.v[lo].r + line.nz * cell.v[lo].z)
      lo = k;
  const auto ref = cell.v[lo];
  const Polygon local = ver::hydro2d::shifted(cell, ref.r, ref.z);
  const Line moved{line.nr, line.nz,
                   line.d - (line.nr * (ref.r - line.ar) + line.nz * (ref.z - line.az)), 0.0, 0.0};
  return ver::hydro2d::polygon_volume(g, ver::hydro2d::clip(local, moved, true), r_origin + ref.r);
}

/// The line's constant without its anchor: n.p <= constant.
double constant(const Line& line) {
  return line.d + line.nr * line.ar + line.nz * line.az;
}

double volume_above(Geometry g, const Polygon& cell, double r_origin, const Line& line) {
  const Line flipped{-line.nr, -line.nz, -line.d, line.ar, line.az};
  return volume_below(g, cell, r_origin, flipped);
}

TEST(Hydro2dYoungs, CutVolumeIsTheTargetForRandomNormalsAndFractions) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), unit(0.0, 1.0);
  const double fractions[] = {1e-12, 1e-9,     1e-6,     1e-3,     0.1,      0.5,
                              0.9,   1 - 1e-3, 1 - 1e-6, 1 - 1e-9, 1 - 1e-12};
  struct Cell {
    double r0, dr, dz;
  };
  const Cell cells[] = {{0.0, 0.1, 0.1}, {0.1, 0.1, 0.3}, {2.0, 0.05, 0.02}, {1000.0, 1e-3, 1e-3}};
  int cuts = 0, most = 0;
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric})
    for (const Cell& c : cells) {
      const Polygon cell = ver::hydro2d::rectangle(0.0, c.dr, 0.0, c.dz);
      const double v = ver::hydro2d::polygon_volume(g, cell, c.r0);
      for (int trial = 0; trial < 40; ++trial) {
        const double a = angle(rng);
        const double f = trial < 11 ? fractions[trial] : unit(rng);
        const double target = f * v;
        const auto cut = ver::hydro2d::cut_region(g, cell, c.r0, std::cos(a), std::sin(a), target);
        ASSERT_TRUE(cut.converged) << "f " << f << " angle " << a << " r0 " << c.r0;
        EXPECT_NEAR(cut.volume, target, 1e-13 * target);
        // the smaller side, evaluated independently from its own extreme vertex
        if (f <= 0.5)
          EXPECT_NEAR(volume_below(g, cell, c.r0, cut.line), target, 1e-12 * target)
              << "f " << f << " angle " << a << " r0 " << c.r0;
        else
          EXPECT_NEAR(volume_above(g, cell, c.r0, cut.line), v - target, 1e-12 * (v - target))
              << "f " << f << " angle " << a << " r0 " << c.r0;
        ++cuts;
        most = std::max(most, cut.iterations);
      }
    }
  EXPECT_EQ(cuts, 2 * 4 * 40);
  EXPECT_LT(most, ver::hydro2d::kCutMaxIterations);
  std::printf("[ ] %d cuts, at most %d Brent iterations\n", cuts, most);
}

TEST(Hydro2dYoungs, NearlyAxisAlignedNormalsCutTheirTargets) {
  // n = (1e-16, -1): the two top vertices' n.p differ by 1.7e-18, below the rounding of n.p
  // itself (the vertices are ordered by n.(p_k - p_best)); the remap's first tests met such
  // normals with targets of 1e-17 of the cell, which did not converge: a part below 1e-15 of
  // the region is now the empty side
  const Polygon cell = ver::hydro2d::rectangle(0.0066666666666666541, 0.023333333333333317, 0.0,
                                               0.016666666666666666);
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric})
    for (const double tilt : {8.1e-17, -8.1e-17, 1e-16})
      for (const double f : {1e-14, 1e-12, 1e-9, 0.5}) {
        const double v = ver::hydro2d::polygon_volume(g, cell, 0.0);
        const auto cut = ver::hydro2d::cut_region(g, cell, 0.0, tilt, -1.0, f * v);
        EXPECT_TRUE(cut.converged) << tilt << " " << f;
        EXPECT_LT(cut.iterations, 30);
        EXPECT_NEAR(volume_below(g, cell, 0.0, cut.line), f * v, 1e-12 * f * v) << tilt << " " << f;
        const auto empty = ver::hydro2d::cut_region(g, cell, 0.0, tilt, -1.0, 1e-17 * v);
        EXPECT_TRUE(empty.converged);
        EXPECT_EQ(volume_below(g, cell, 0.0, empty.line), 0.0);
      }
}

TEST(Hydro2dYoungs, KnownLinesGiveTheirExactVolumes) {
  const double r0 = 0.3, dr = 0.2, dz = 0.5;
  const Polygon cell = ver::hydro2d::rectangle(0.0, dr, 0.0, dz);
  const auto axi = Geometry::kAxisymmetric;
  // a horizontal line at height h: pi ((r0 + dr)^2 - r0^2) h
  const double h = 0.17;
  auto cut = ver::hydro2d::cut_region(axi, cell, r0, 0.0, 1.0,
                                      kPi * ((r0 + dr) * (r0 + dr) - r0 * r0) * h);
  EXPECT_NEAR(constant(cut.line), h, 1e-14);
  // a vertical line at r0 + w: pi ((r0 + w)^2 - r0^2) dz, the material inside (normal +r)
  const double w = 0.05;
  cut =
      ver::hydro2d::cut_region(axi, cell, r0, 1.0, 0.0, kPi * ((r0 + w) * (r0 + w) - r0 * r0) * dz);
  EXPECT_NEAR(constant(cut.line), w, 1e-14);
  // the material outside (normal -r): the line's constant is -w
  cut = ver::hydro2d::cut_region(axi, cell, r0, -1.0, 0.0,
                                 kPi * ((r0 + dr) * (r0 + dr) - (r0 + w) * (r0 + w)) * dz);
  EXPECT_NEAR(constant(cut.line), -w, 1e-14);
  // the corner triangle of legs a: area a^2 / 2, centroid at r0 + a / 3 (Pappus), or the area
  const double a = 0.12, s = std::sqrt(0.5);
  cut = ver::hydro2d::cut_region(axi, cell, r0, s, s, 2.0 * kPi * 0.5 * a * a * (r0 + a / 3.0));
  EXPECT_NEAR(constant(cut.line), a * s, 1e-14);
  cut = ver::hydro2d::cut_region(Geometry::kPlanar, cell, r0, s, s, 0.5 * a * a);
  EXPECT_NEAR(constant(cut.line), a * s, 1e-14);
  // the empty and the full cell: the lowest and the highest vertex
  cut = ver::hydro2d::cut_region(axi, cell, r0, s, s, 0.0);
  EXPECT_EQ(constant(cut.line), 0.0);
  cut = ver::hydro2d::cut_region(axi, cell, r0, s, s, 1e3);
  EXPECT_NEAR(constant(cut.line), (dr + dz) * s, 1e-15);
}

TEST(Hydro2dYoungs, MirrorImagesGiveMirroredLines) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), unit(0.01, 0.99);
  const double dr = 0.3, dz = 0.2;
  const Polygon cell = ver::hydro2d::rectangle(0.0, dr, 0.0, dz);
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    const double r0 = g == Geometry::kPlanar ? 0.0 : 0.4;
    const double v = ver::hydro2d::polygon_volume(g, cell, r0);
    for (int trial = 0; trial < 50; ++trial) {
      const double a = angle(rng), f = unit(rng);
      const double nr = std::cos(a), nz = std::sin(a);
      const auto cut = ver::hydro2d::cut_region(g, cell, r0, nr, nz, f * v);
      // z -> dz - z: nr r - nz z' <= d - nz dz
      const auto mz = ver::hydro2d::cut_region(g, cell, r0, nr, -nz, f * v);
      EXPECT_NEAR(constant(mz.line), constant(cut.line) - nz * dz, 1e-13);
      // the complement: the other side of the same line
      const auto co = ver::hydro2d::cut_region(g, cell, r0, -nr, -nz, (1.0 - f) * v);
      EXPECT_NEAR(constant(co.line), -constant(cut.line), 1e-13);
      if (g == Geometry::kPlanar) {  // r -> dr - r
        const auto mr = ver::hydro2d::cut_region(g, cell, r0, -nr, nz, f * v);
        EXPECT_NEAR(constant(mr.line), constant(cut.line) - nr * dr, 1e-13);
      }
    }
  }
}

TEST(Hydro2dYoungs, LinearFractionFieldGivesItsNormalOnAStretchedMesh) {
  const double rc[3] = {0.1, 0.25, 0.6}, zc[3] = {-0.2, 0.1, 0.15};
  const double a = 0.8, b = -1.7;
  double f[3][3];
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) f[j][i] = 0.5 + a * rc[i] + b * zc[j];
  const Line n = ver::hydro2d::youngs_normal(f, rc, zc);
  const double norm = std::hypot(a, b);
  EXPECT_NEAR(n.nr, -a / norm, 1e-14);
  EXPECT_NEAR(n.nz, -b / norm, 1e-14);
  double flat[3][3] = {{0.3, 0.3, 0.3}, {0.3, 0.3, 0.3}, {0.3, 0.3, 0.3}};
  const Line none = ver::hydro2d::youngs_normal(flat, rc, zc);
  EXPECT_EQ(none.nr, 1.0);
  EXPECT_EQ(none.nz, 0.0);
}

TEST(Hydro2dYoungs, OnionSkinLayersAndTheirPartsOfAStrip) {
  // three horizontal layers (normals +z): 0.2, 0.5 and the rest of the height
  const double r0 = 1.0, dr = 0.4, dz = 1.0;
  const auto g = Geometry::kAxisymmetric;
  const Polygon cell = ver::hydro2d::rectangle(0.0, dr, 0.0, dz);
  const double ring = kPi * ((r0 + dr) * (r0 + dr) - r0 * r0);
  const double target[3] = {ring * 0.2, ring * 0.5, ring * 0.3};
  const Line normal[3] = {{0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}};
  const auto parts = ver::hydro2d::reconstruct(g, cell, r0, 3, target, normal);
  EXPECT_EQ(parts.failures, 0);
  EXPECT_NEAR(constant(parts.line[0]), 0.2, 1e-14);
  EXPECT_NEAR(constant(parts.line[1]), 0.7, 1e-14);
  // the strip r in [r0 + 0.3, r0 + 0.4] holds each layer's share of its volume
  const Polygon strip = ver::hydro2d::rectangle(0.3, dr, 0.0, dz);
  double out[3];
  ver::hydro2d::region_volumes(g, strip, r0, parts, out);
  const double sring = kPi * ((r0 + dr) * (r0 + dr) - (r0 + 0.3) * (r0 + 0.3));
  EXPECT_NEAR(out[0], 0.2 * sring, 1e-14 * sring);
  EXPECT_NEAR(out[1], 0.5 * sring, 1e-14 * sring);
  EXPECT_NEAR(out[2], 0.3 * sring, 1e-14 * sring);
  // oblique normals: each part of the cell is its target, the parts of a strip add up
  const Line oblique[3] = {{0.6, 0.8, 0.0}, {-0.8, 0.6, 0.0}, {1.0, 0.0, 0.0}};
  const auto skew = ver::hydro2d::reconstruct(g, cell, r0, 3, target, oblique);
  double whole[3];
  ver::hydro2d::region_volumes(g, cell, r0, skew, whole);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(whole[k], target[k], 1e-13 * target[k]);
  ver::hydro2d::region_volumes(g, strip, r0, skew, out);
  EXPECT_NEAR(out[0] + out[1] + out[2], sring, 1e-14 * sring);
  for (double x : out) EXPECT_GE(x, 0.0);
}

TEST(Hydro2dYoungs, LviraRecoversStraightLinesInBothGeometries) {
  // the 3 x 3 fractions of a straight line (exact r-z volumes): Youngs' normal is off by a few
  // degrees, LVIRA's within 1e-5 rad, on the axis and off it
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), shift(-0.3, 0.3);
  int worse = 0, trials = 0;
  for (const auto g : {Geometry::kPlanar, Geometry::kAxisymmetric})
    for (const double r_c : {0.0, 0.1, 3.0}) {  // the centre column's inner radius
      const double dr = 0.1, dz = 0.08;
      for (int trial = 0; trial < 20; ++trial) {
        const double a = angle(rng), nr = std::cos(a), nz = std::sin(a);
        // the line through the centre cell's middle, shifted by up to 0.3 cells
        const Line line{nr, nz, shift(rng) * dr, 0.5 * dr, 0.5 * dz};
        ver::hydro2d::Stencil st;
        st.r_origin = r_c;
        double f[3][3], rc[3], zc[3];
        for (int k = 0; k < 3; ++k) {
          st.r0[k] = (k - 1) * dr;
          st.r1[k] = k * dr;
          st.z0[k] = (k - 1) * dz;
          st.z1[k] = k * dz;
          rc[k] = r_c + (k - 0.5) * dr;
          zc[k] = (k - 0.5) * dz;
        }
        const bool axis = g == Geometry::kAxisymmetric && r_c == 0.0;  // no column at r < 0
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c) {
            st.used[b][c] = !(axis && c == 0);
            const Polygon cell = ver::hydro2d::rectangle(st.r0[c], st.r1[c], st.z0[b], st.z1[b]);
            const double v = ver::hydro2d::polygon_volume(g, cell, r_c);
            st.f[b][c] = st.used[b][c] ? volume_below(g, cell, r_c, line) / v : 0.0;
            f[b][c] = st.f[b][c];
          }
        if (axis)
          for (auto& row : f) row[0] = row[1];  // the remap's clamped stencil on the axis
        if (st.f[1][1] < 1e-6 || st.f[1][1] > 1.0 - 1e-6) continue;  // the line misses the cell
        const Line youngs = ver::hydro2d::youngs_normal(f, rc, zc);
        int iterations = 0;
        const Line refined = ver::hydro2d::lvira_normal(g, st, youngs, iterations);
        const double err_y = std::acos(std::min(1.0, youngs.nr * nr + youngs.nz * nz));
        const double err_l = std::acos(std::min(1.0, refined.nr * nr + refined.nz * nz));
        EXPECT_LT(err_l, 1e-5) << "geometry " << static_cast<int>(g) << " r " << r_c << " angle "
                               << a << " Youngs off by " << err_y;
        EXPECT_LE(iterations, ver::hydro2d::kLviraMaxIterations);
        if (err_y > 1e-3) ++worse;
        ++trials;
      }
    }
  EXPECT_GT(trials, 60);
  EXPECT_GT(worse, trials / 2);  // Youngs' normal is not exact for most of them
}

}  // namespace
