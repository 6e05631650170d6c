// The 2D host's fixed (Eulerian) mesh: a rectilinear grid of nr x nz cells, with node
// coordinates r[0..nr] along the first axis (r, or x in planar geometry) and z[0..nz] along
// the second. Cells are numbered along rows, c = j nr + i (i along r, j along z), so that a
// block of cells handed to the VER hooks is a run of consecutive cells of one row; nodes are
// numbered n = j (nr + 1) + i.
#pragma once

#include <vector>

#include "driver_stub/hydro2d/mesh/rz_geometry.hpp"

namespace ver::hydro2d {

struct RzMesh {
  Geometry geometry = Geometry::kAxisymmetric;
  int nr = 0;
  int nz = 0;
  std::vector<double> r;  // nr + 1 node coordinates, cm, increasing (axisymmetric: r[0] >= 0)
  std::vector<double> z;  // nz + 1 node coordinates, cm, increasing

  int cells() const { return nr * nz; }
  int nodes() const { return (nr + 1) * (nz + 1); }
  int cell(int i, int j) const { return j * nr + i; }
  int node(int i, int j) const { return j * (nr + 1) + i; }

  /// Volume of cell (i, j), cm^3: pi (r_{i+1}^2 - r_i^2) dz, or dr dz (planar, 1 cm deep).
  double cell_volume(int i, int j) const;
  /// Area of the face r = r[i] between cells (i - 1, j) and (i, j), cm^2: 2 pi r_i dz_j, or
  /// dz_j (planar). Zero on the axis.
  double face_area_r(int i, int j) const;
  /// Area of the face z = z[j] between cells (i, j - 1) and (i, j), cm^2:
  /// pi (r_{i+1}^2 - r_i^2), or dr_i (planar).
  double face_area_z(int i, int j) const;
};

/// A uniform mesh of nr x nz cells on [r0, r1] x [z0, z1]. Throws std::invalid_argument
/// (naming the value) for fewer than one cell, an empty or inverted range, or r0 < 0 in
/// axisymmetric geometry.
RzMesh make_uniform_mesh(Geometry geometry, double r0, double r1, int nr, double z0, double z1,
                         int nz);

}  // namespace ver::hydro2d
