// The 2D host's mesh and plane geometry: cell volumes from the closed forms equal the volumes
// of the cells' polygons (Pappus), they add up to the cylinder's volume, and the face areas
// are the derivatives of the volumes (d V / d r = face area).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "driver_stub/hydro2d/mesh/rz_mesh.hpp"

namespace {

using ver::hydro2d::Geometry;
using ver::hydro2d::Point;

TEST(Hydro2dMesh, CellVolumesArePolygonVolumesAndFillTheCylinder) {
  const auto mesh =
      ver::hydro2d::make_uniform_mesh(Geometry::kAxisymmetric, 0.0, 3.0, 7, -1.0, 2.0, 5);
  double total = 0.0;
  for (int j = 0; j < mesh.nz; ++j)
    for (int i = 0; i < mesh.nr; ++i) {
      const std::array<Point, 4> quad{Point{mesh.r[i], mesh.z[j]}, Point{mesh.r[i + 1], mesh.z[j]},
                                      Point{mesh.r[i + 1], mesh.z[j + 1]},
                                      Point{mesh.r[i], mesh.z[j + 1]}};
      const double v = ver::hydro2d::volume(Geometry::kAxisymmetric, quad);
      EXPECT_NEAR(v, mesh.cell_volume(i, j), 1e-14 * v);
      total += v;
    }
  const double cylinder = std::numbers::pi * 3.0 * 3.0 * 3.0;
  EXPECT_NEAR(total, cylinder, 1e-13 * cylinder);
}

TEST(Hydro2dMesh, ClockwiseGivesNegativeVolumeAndPlanarIsTheArea) {
  const std::array<Point, 3> ccw{Point{1.0, 0.0}, Point{2.0, 0.0}, Point{1.0, 1.0}};
  const std::array<Point, 3> cw{ccw[0], ccw[2], ccw[1]};
  const auto m = ver::hydro2d::area_moment(ccw);
  EXPECT_DOUBLE_EQ(m.area, 0.5);
  EXPECT_DOUBLE_EQ(m.r_moment, 0.5 * (1.0 + 2.0 + 1.0) / 3.0);  // area times the centroid's r
  EXPECT_DOUBLE_EQ(ver::hydro2d::volume(Geometry::kAxisymmetric, cw),
                   -ver::hydro2d::volume(Geometry::kAxisymmetric, ccw));
  EXPECT_DOUBLE_EQ(ver::hydro2d::volume(Geometry::kPlanar, ccw), 0.5);
}

TEST(Hydro2dMesh, FaceAreasAreTheDerivativesOfTheVolumes) {
  for (const auto geometry : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    const auto mesh = ver::hydro2d::make_uniform_mesh(geometry, 0.5, 2.5, 4, 0.0, 1.0, 2);
    // moving the face r = r[2] by h changes cell (1, 0)'s volume by face_area_r(2, 0) h + O(h^2)
    const double h = 1e-6;
    auto moved = mesh;
    moved.r[2] += h;
    const double dv = moved.cell_volume(1, 0) - mesh.cell_volume(1, 0);
    EXPECT_NEAR(dv / h, mesh.face_area_r(2, 0), 1e-5 * mesh.face_area_r(2, 0));
    auto lifted = mesh;
    lifted.z[1] += h;
    const double dz = lifted.cell_volume(3, 0) - mesh.cell_volume(3, 0);
    EXPECT_NEAR(dz / h, mesh.face_area_z(3, 1), 1e-8 * mesh.face_area_z(3, 1));
  }
  const auto mesh =
      ver::hydro2d::make_uniform_mesh(Geometry::kAxisymmetric, 0.0, 1.0, 2, 0.0, 1.0, 2);
  EXPECT_EQ(mesh.face_area_r(0, 1), 0.0);  // the axis
  EXPECT_EQ(mesh.cell(1, 1), 3);
  EXPECT_EQ(mesh.node(2, 1), 5);
}

TEST(Hydro2dMesh, BadMeshesAreRefused) {
  EXPECT_THROW(ver::hydro2d::make_uniform_mesh(Geometry::kAxisymmetric, -0.1, 1.0, 2, 0.0, 1.0, 2),
               std::invalid_argument);
  EXPECT_THROW(ver::hydro2d::make_uniform_mesh(Geometry::kPlanar, 0.0, 1.0, 0, 0.0, 1.0, 2),
               std::invalid_argument);
  EXPECT_THROW(ver::hydro2d::make_uniform_mesh(Geometry::kPlanar, 0.0, 1.0, 2, 1.0, 1.0, 2),
               std::invalid_argument);
  EXPECT_THROW(ver::hydro2d::make_uniform_mesh(Geometry::kPlanar, 0.0, NAN, 2, 0.0, 1.0, 2),
               std::invalid_argument);
}

}  // namespace
