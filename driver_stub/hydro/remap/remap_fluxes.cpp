#include "driver_stub/hydro/remap/remap_fluxes.hpp"

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/remap/van_leer.hpp"

namespace ver::hydro {

namespace {

constexpr double kPure = 1.0 - 1e-9;
constexpr double kZero6[6] = {0, 0, 0, 0, 0, 0};  // an inflow's stress deviator

/// Where the values of a face flux come from.
struct Donor {
  int cell = -1;              // -1: the exterior
  bool second = false;        // linear reconstruction allowed
  double offset = 0.0;        // centroid of the swept part - centre of the donor cell
  double dl = 1.0, dr = 1.0;  // distances to the neighbouring centres
};

double centre(const State& s, int j) {
  return 0.5 * (s.x[j] + s.x[j + 1]);
}

bool pure(const State& s, const MaterialField& f, int j) {
  return j >= 0 && j < s.cells && f.vol[j] >= kPure * (s.x[j + 1] - s.x[j]);
}

Donor donor_of(const State& s, const MaterialField& f, int face, double fv) {
  Donor d;
  const int n = s.cells;
  d.cell = fv > 0.0 ? face - 1 : face;
  if (d.cell < 0 || d.cell >= n) {
    d.cell = -1;
    return d;
  }
  const int j = d.cell;
  d.second = pure(s, f, j - 1) && pure(s, f, j) && pure(s, f, j + 1);
  if (d.second) {
    const double c = centre(s, j);
    const double swept = std::abs(fv);
    d.offset = fv > 0.0 ? (s.x[j + 1] - 0.5 * swept) - c : (s.x[j] + 0.5 * swept) - c;
    d.dl = c - centre(s, j - 1);
    d.dr = centre(s, j + 1) - c;
  }
  return d;
}

/// The reconstructed value of phi (stride values per cell, component c) for the flux.
double value(const Donor& d, const double* phi, int stride, int c) {
  const double mid = phi[static_cast<long>(stride) * d.cell + c];
  if (!d.second) return mid;
  const double lo = phi[static_cast<long>(stride) * (d.cell - 1) + c];
  const double hi = phi[static_cast<long>(stride) * (d.cell + 1) + c];
  // uniform and finite (most stress and extra-variable columns, the zeros among them): the
  // limited slope is exactly 0.0, so this is the value below without its two divisions
  if (lo == mid && hi == mid && mid - mid == 0.0) return mid + 0.0 * d.offset;
  return mid + van_leer((mid - lo) / d.dl, (hi - mid) / d.dr) * d.offset;
}

/// Applies a signed amount `q` flowing rightwards through `face` to the sums `acc` (stride,
/// component c): the left cell loses it, the right cell gains it.
void flow(std::vector<double>& acc, int stride, int c, int face, int n, double q) {
  if (face > 0) acc[static_cast<std::size_t>(stride) * (face - 1) + c] -= q;
  if (face < n) acc[static_cast<std::size_t>(stride) * face + c] += q;
}

}  // namespace

void material_fluxes(Hydro& h) {
  State& s = h.state;
  const int n = s.cells;
  std::fill(h.face_mass.begin(), h.face_mass.end(), 0.0);
  for (int k = 0; k < h.nmat(); ++k) {
    const Material& m = h.materials[k];
    const MaterialField& f = s.mats[k];
    MaterialScratch& w = h.scratch[k];
    const int nx = m.nxv();
    w.xv_advect.resize(static_cast<std::size_t>(nx));  // no allocation after the first cycle
    for (int r = 0; r < nx; ++r) w.xv_advect[r] = m.vars[r].advect;
    const Advect* advect = w.xv_advect.data();
    for (int j = 0; j < n; ++j) {
      w.acc_vol[j] = f.vol[j];
      w.acc_mass[j] = f.mass[j];
      w.acc_e[j] = f.mass[j] * f.e[j];
      for (int c = 0; c < 6; ++c) w.acc_s[6 * j + c] = f.vol[j] * f.s[6 * j + c];
      for (int r = 0; r < nx; ++r) {
        const double weight = advect[r] == Advect::kVolume ? f.vol[j] : f.mass[j];
        w.acc_xv[static_cast<std::size_t>(nx) * j + r] =
            weight * f.xv[static_cast<std::size_t>(nx) * j + r];
      }
    }
    for (int i = 0; i <= n; ++i) {
      const double fv = w.face_vol[i];
      if (fv == 0.0) continue;
      const Donor d = donor_of(s, f, i, fv);
      double rho, e;
      const double* s_ext = nullptr;
      const double* x_ext = nullptr;
      if (d.cell >= 0) {
        rho = value(d, f.rho.data(), 1, 0);
        e = value(d, f.e.data(), 1, 0);
      } else {  // the exterior: an inflow state, or the boundary cell (transmissive)
        const BoundarySide& side = i == 0 ? h.left : h.right;
        if (side.kind == BoundaryKind::kInflow) {
          rho = side.rho;
          e = side.e;
          s_ext = kZero6;
          x_ext = side.xv.data();
        } else {
          const int j = i == 0 ? 0 : n - 1;
          rho = f.rho[j];
          e = f.e[j];
          s_ext = f.s.data() + 6L * j;
          x_ext = f.xv.data() + static_cast<long>(nx) * j;
        }
      }
      const double mflux = rho * fv;
      flow(w.acc_vol, 1, 0, i, n, fv);
      flow(w.acc_mass, 1, 0, i, n, mflux);
      flow(w.acc_e, 1, 0, i, n, mflux * e);
      h.face_mass[i] += mflux;
      for (int c = 0; c < 6; ++c) {
        const double sv = s_ext ? s_ext[c] : value(d, f.s.data(), 6, c);
        flow(w.acc_s, 6, c, i, n, sv * fv);
      }
      for (int r = 0; r < nx; ++r) {
        const double xv = x_ext ? x_ext[r] : value(d, f.xv.data(), nx, r);
        flow(w.acc_xv, nx, r, i, n, xv * (advect[r] == Advect::kVolume ? fv : mflux));
      }
      // the balance: what enters or leaves the mesh
      if (i == 0 || i == n) {
        const double inwards = i == 0 ? mflux : -mflux;
        if (inwards > 0.0) {
          s.balance.mass_in += inwards;
          s.balance.energy_in += inwards * e;
        } else {
          s.balance.mass_out -= inwards;
          s.balance.energy_out -= inwards * e;
        }
      }
    }
  }
}

void finish_materials(Hydro& h) {
  State& s = h.state;
  const int n = s.cells, nm = h.nmat();
  const double vf_min = h.deck.control.vf_min;
  for (int j = 0; j < n; ++j) {
    const double v = s.x_fixed[j + 1] - s.x_fixed[j];
    double filled = 0.0;
    for (int k = 0; k < nm; ++k) {
      MaterialScratch& w = h.scratch[k];
      if (w.acc_vol[j] > vf_min * v && w.acc_mass[j] > 0.0) {
        filled += w.acc_vol[j];
        continue;
      }
      if (w.acc_mass[j] != 0.0 || w.acc_vol[j] != 0.0) {  // a sliver: removed, counted
        s.balance.mass_removed += w.acc_mass[j];
        s.balance.energy_removed += w.acc_e[j];
      }
      w.acc_vol[j] = 0.0;
      w.acc_mass[j] = 0.0;
    }
    // round-off: an overfull cell is scaled into its volume; a gap below 1e-9 is closed
    const double scale = filled > v || (filled > 0.0 && v - filled < 1e-9 * v) ? v / filled : 1.0;
    for (int k = 0; k < nm; ++k) {
      const Material& m = h.materials[k];
      MaterialField& f = s.mats[k];
      MaterialScratch& w = h.scratch[k];
      const int nx = m.nxv();
      const bool had = f.vol[j] > 0.0;
      if (!(w.acc_vol[j] > 0.0)) {
        f.vol[j] = f.mass[j] = f.rho[j] = f.e[j] = 0.0;
        f.p[j] = f.T[j] = f.cs[j] = f.usm[j] = 0.0;
        for (int c = 0; c < 6; ++c) f.s[6 * j + c] = 0.0;
        for (int r = 0; r < nx; ++r) f.xv[static_cast<std::size_t>(nx) * j + r] = 0.0;
        continue;
      }
      const double vol = w.acc_vol[j], mass = w.acc_mass[j];
      for (int c = 0; c < 6; ++c) f.s[6 * j + c] = w.acc_s[6 * j + c] / vol;
      for (int r = 0; r < nx; ++r) {
        const std::size_t at = static_cast<std::size_t>(nx) * j + r;
        const Advect a = w.xv_advect[r];          // material_fluxes filled it
        if (a == Advect::kNone && had) continue;  // keeps its value
        f.xv[at] = w.acc_xv[at] / (a == Advect::kVolume ? vol : mass);
      }
      f.vol[j] = vol * scale;
      f.mass[j] = mass;
      f.rho[j] = mass / f.vol[j];
      f.e[j] = w.acc_e[j] / mass;
    }
  }
}

}  // namespace ver::hydro
