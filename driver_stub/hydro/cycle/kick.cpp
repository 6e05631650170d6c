#include "driver_stub/hydro/cycle/kick.hpp"

#include "driver_stub/hydro/cycle/boundary.hpp"

namespace ver::hydro {

namespace {

constexpr double kTinyMass = 1e-300;

/// Exterior traction parameters of one side for the implicit boundary update.
struct SideForce {
  double p_ext, u_ext, z;
};

SideForce side_force(const Hydro& h, const BoundarySide& side, int cell) {
  return SideForce{side.kind == BoundaryKind::kFree ? 0.0 : side.p_ext, side.u_ext,
                   boundary_impedance(h, side, cell)};
}

/// The interior force on node i (boundary nodes: the interior cell's part only, plus p_ext).
double interior_force(const std::vector<double>& sigma, int i, int n, double p_left,
                      double p_right) {
  if (i == 0) return sigma[0] + p_left;
  if (i == n) return -p_right - sigma[n - 1];
  return sigma[i] - sigma[i - 1];
}

}  // namespace

void stresses_and_masses(const Hydro& h, std::vector<double>& sigma,
                         std::vector<double>& node_mass) {
  const State& s = h.state;
  const int n = s.cells;
  std::fill(node_mass.begin(), node_mass.end(), 0.0);
  for (int j = 0; j < n; ++j) {
    const double v = s.x[j + 1] - s.x[j];
    double sig = 0.0, m = 0.0;
    for (const auto& f : s.mats) {
      if (!f.present(j)) continue;
      sig += f.vol[j] / v * (f.s[6 * j] - f.p[j]);
      m += f.mass[j];
    }
    sigma[j] = sig - s.q[j];
    node_mass[j] += 0.5 * m;
    node_mass[j + 1] += 0.5 * m;
  }
}

void kick(Hydro& h, double dt_kick) {
  State& s = h.state;
  const int n = s.cells;
  stresses_and_masses(h, h.sigma, h.node_mass);
  const SideForce left = side_force(h, h.left, 0), right = side_force(h, h.right, n - 1);
  for (int i = 0; i <= n; ++i) {
    const double m = h.node_mass[i];
    const double u_old = s.u[i];
    if (!(m > kTinyMass)) {
      s.u[i] = 0.0;
      continue;
    }
    const double f = interior_force(h.sigma, i, n, left.p_ext, right.p_ext);
    if (i == 0 || i == n) {
      const BoundarySide& side = i == 0 ? h.left : h.right;
      const SideForce& sf = i == 0 ? left : right;
      if (side.kind == BoundaryKind::kWall) {
        s.u[i] = 0.0;
        continue;
      }
      const double a = dt_kick * sf.z / m;
      s.u[i] = (u_old + dt_kick / m * (f + sf.z * sf.u_ext)) / (1.0 + a);
      // exterior force on the node: +p_ext on the left, -p_ext on the right, and the impedance
      const double f_ext = (i == 0 ? sf.p_ext : -sf.p_ext) - sf.z * (s.u[i] - sf.u_ext);
      s.balance.boundary_work += dt_kick * f_ext * 0.5 * (u_old + s.u[i]);
      continue;
    }
    s.u[i] = u_old + dt_kick * f / m;
  }
}

std::vector<double> velocity_now(const Hydro& h) {
  const State& s = h.state;
  const int n = s.cells;
  std::vector<double> u = s.u;
  if (!(s.dt_prev > 0.0)) return u;
  std::vector<double> sigma(static_cast<std::size_t>(n)), mass(s.x.size());
  stresses_and_masses(h, sigma, mass);
  const SideForce left = side_force(h, h.left, 0), right = side_force(h, h.right, n - 1);
  const double half = 0.5 * s.dt_prev;
  for (int i = 0; i <= n; ++i) {
    if (!(mass[i] > kTinyMass)) continue;
    double f = interior_force(sigma, i, n, left.p_ext, right.p_ext);
    if (i == 0 || i == n) {
      const BoundarySide& side = i == 0 ? h.left : h.right;
      if (side.kind == BoundaryKind::kWall) continue;
      const SideForce& sf = i == 0 ? left : right;
      f -= sf.z * (s.u[i] - sf.u_ext);
    }
    u[i] += half * f / mass[i];
  }
  return u;
}

}  // namespace ver::hydro
