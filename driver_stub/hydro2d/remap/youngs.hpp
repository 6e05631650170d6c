// Youngs' piecewise linear interface (PLIC) in r-z volume (docs/host2d.md, "Remap"): the
// interface normal from the gradient of the volume fraction over the 3 x 3 cells around a cell
// (Youngs 1982), and the line with that normal which cuts a convex region so that the
// material's side holds a given volume, volumes in r-z (Pappus) rather than areas.
#pragma once

#include "driver_stub/hydro2d/remap/plic_polygon.hpp"

namespace ver::hydro2d {

/// The unit normal pointing out of the material, -grad f / |grad f|: the gradient is the mean
/// of the four corner gradients of the cell, each from the 2 x 2 cells around its corner
/// (the 1-2-1 stencil on a uniform mesh). f[b][a]: the fraction (material volume / cell
/// volume) of cell (i - 1 + a, j - 1 + b); rc, zc the centres of the three columns and rows.
/// A flat neighbourhood (|grad f| = 0) gives (1, 0).
Line youngs_normal(const double f[3][3], const double rc[3], const double zc[3]);

/// The outcome of a line constant solve.
struct Cut {
  Line line;            // the normal, an anchor vertex and d: the material side holds target
  double volume = 0.0;  // the material side's volume at d
  int iterations = 0;
  bool converged = false;  // |volume - target| <= 1e-14 target, or the bracket at round-off
};

inline constexpr int kCutMaxIterations = 100;
inline constexpr double kCutNegligible = 1e-15;  // a smaller part of a region is round-off

/// Solves for d such that the part of the convex `region` (r measured from r_origin) with
/// nr r + nz z <= d has the volume `target` (clamped into [0, volume(region)]; a target
/// within 1e-15 of the region's volume of either end gives that end's extreme vertex): Brent's
/// method on the bracket spanned by the region's vertices, on the smaller of the two sides and
/// in coordinates from that side's extreme vertex (so that a fraction near 1 is as precise as
/// one near 0), tolerance 1e-14 relative, at most kCutMaxIterations.
Cut cut_region(Geometry geometry, const Polygon& region, double r_origin, double nr, double nz,
               double target);

}  // namespace ver::hydro2d
