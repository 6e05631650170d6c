// Helpers of the 2D host's tests: set-ups of an ideal gas on an r-z (or planar) mesh, the
// state's values by cell and row, and L1 norms against exact profiles.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "driver_stub/hydro2d/cycle/balance2d.hpp"
#include "driver_stub/hydro2d/cycle/cycle2d.hpp"
#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::test2d {

using hydro2d::Boundary2d;
using hydro2d::Geometry;

/// One ideal gas (gamma, cv = 1) on nr x nz cells of [r0, r1] x [z0, z1], filled by one region
/// of density 1 and pressure p (more regions may be added by the caller).
inline hydro2d::Setup2d gas_setup(Geometry g, int nr, int nz, double r1, double z1, double gamma,
                                  double p, double r0 = 0.0, double z0 = 0.0) {
  hydro2d::Setup2d s;
  s.geometry = g;
  s.r0 = r0;
  s.r1 = r1;
  s.z0 = z0;
  s.z1 = z1;
  s.nr = nr;
  s.nz = nz;
  const bool axis = g == Geometry::kAxisymmetric && r0 == 0.0;
  s.sides = {axis ? Boundary2d::kAxis : Boundary2d::kWall, Boundary2d::kWall, Boundary2d::kWall,
             Boundary2d::kWall};
  hydro2d::Gas2d gas;
  gas.gamma = gamma;
  gas.cv = 1.0;
  s.materials.push_back(gas);
  hydro2d::Region2d all;
  all.r_lo = r0;
  all.r_hi = r1;
  all.z_lo = z0;
  all.z_hi = z1;
  all.rho = 1.0;
  all.p = p;
  s.regions.push_back(all);
  return s;
}

/// Sets the node velocities to u(r, z) and records the initial energy again.
inline void set_velocity(hydro2d::Host2d& h,
                         const std::function<std::array<double, 2>(double, double)>& u) {
  auto& s = h.state;
  for (std::size_t n = 0; n < s.r.size(); ++n) {
    const auto v = u(s.r[n], s.z[n]);
    s.ur[n] = v[0];
    s.uz[n] = v[1];
  }
  if (h.side(hydro2d::Side::kRLow) == Boundary2d::kAxis)
    for (int j = 0; j <= s.mesh.nz; ++j) s.ur[s.mesh.node(0, j)] = 0.0;
  s.initial_energy = hydro2d::totals(s).total();
}

/// The cell's centre (mean of its four nodes).
inline std::array<double, 2> centre(const hydro2d::State2d& s, int i, int j) {
  const int n0 = s.mesh.node(i, j), n1 = n0 + 1, n3 = n0 + s.mesh.nr + 1, n2 = n3 + 1;
  return {0.25 * (s.r[n0] + s.r[n1] + s.r[n2] + s.r[n3]),
          0.25 * (s.z[n0] + s.z[n1] + s.z[n2] + s.z[n3])};
}

/// The mixture density of cell c.
inline double density(const hydro2d::State2d& s, int c) {
  double m = 0.0, v = 0.0;
  for (const auto& f : s.mats) {
    m += f.mass[c];
    v += f.vol[c];
  }
  return m / v;
}

/// sum |rho - exact(centre)| V / sum V over the cells whose centre `keep` accepts.
inline double l1_density(const hydro2d::State2d& s,
                         const std::function<double(double, double)>& exact,
                         const std::function<bool(double, double)>& keep = nullptr) {
  double err = 0.0, vol = 0.0;
  for (int j = 0; j < s.mesh.nz; ++j)
    for (int i = 0; i < s.mesh.nr; ++i) {
      const auto x = centre(s, i, j);
      if (keep && !keep(x[0], x[1])) continue;
      const int c = s.mesh.cell(i, j);
      double v = 0.0;
      for (const auto& f : s.mats) v += f.vol[c];
      err += std::abs(density(s, c) - exact(x[0], x[1])) * v;
      vol += v;
    }
  return err / vol;
}

/// The observed order log2(e_coarse / e_fine) of errors on meshes refined by 2.
inline double order(double coarse, double fine) {
  return std::log2(coarse / fine);
}

}  // namespace ver::test2d
