#include "driver_stub/hydro2d/remap/sweep_materials.hpp"

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/remap/van_leer.hpp"

namespace ver::hydro2d {

namespace {

using hydro::Advect;

constexpr double kPure = 1.0 - 1e-9;

/// Where the values of a face flux come from, along the sweep's line.
struct Donor {
  int cell = -1, lo = -1, hi = -1;  // the donor and its neighbours along the line
  bool second = false;              // linear reconstruction allowed
  bool exterior = false;            // the flux comes from outside the mesh
  double offset = 0.0;              // the strip's centre - the donor rectangle's centre
  double dl = 1.0, dr = 1.0;        // distances to the neighbouring centres
};

/// Fixed node coordinate q of the sweep's line (r for rows, z for columns).
double node_at(const RzMesh& m, const Axis& axis, int q) {
  return axis.along_r ? m.r[q] : m.z[q];
}

Donor donor_of(const State2d& s, const Remap2dWork& w, const hydro::MaterialField& f,
               const Axis& axis, int line, int face, double fv) {
  Donor d;
  const RzMesh& m = s.mesh;
  const int n = axis.length();
  const int p = fv > 0.0 ? face - 1 : face;
  if (p < 0 || p >= n) {  // the exterior: the edge cell (transmissive, wall) or an inflow
    d.cell = axis.cell(line, p < 0 ? 0 : n - 1);
    d.exterior = true;
    return d;
  }
  d.cell = axis.cell(line, p);
  if (p < 1 || p > n - 2) return d;
  d.lo = axis.cell(line, p - 1);
  d.hi = axis.cell(line, p + 1);
  auto pure = [&](int c) { return f.vol[c] >= kPure * w.v_cur[c]; };
  d.second = pure(d.lo) && pure(d.cell) && pure(d.hi);
  if (!d.second) return d;
  const std::vector<double>& dv = axis.along_r ? w.dv_r : w.dv_z;
  double wl = 0.0, wr = 0.0;
  face_shift(m, axis, line, p, dv[axis.face(line, p)], wl);
  face_shift(m, axis, line, p + 1, dv[axis.face(line, p + 1)], wr);
  const double x0 = node_at(m, axis, p - 1), x1 = node_at(m, axis, p), x2 = node_at(m, axis, p + 1),
               x3 = node_at(m, axis, p + 2);
  const double width = x2 - x1;
  d.offset = fv > 0.0 ? 0.5 * (width - wl) : -0.5 * (width + wr);
  d.dl = 0.5 * (x2 - x0);
  d.dr = 0.5 * (x3 - x1);
  return d;
}

/// The reconstructed value of phi (stride values per cell, component k) for the flux.
double value(const Donor& d, const double* phi, int stride, int k) {
  const double mid = phi[static_cast<long>(stride) * d.cell + k];
  if (!d.second) return mid;
  const double lo = phi[static_cast<long>(stride) * d.lo + k];
  const double hi = phi[static_cast<long>(stride) * d.hi + k];
  return mid + hydro::van_leer((mid - lo) / d.dl, (hi - mid) / d.dr) * d.offset;
}

/// `q` flowing through face p of the line towards +: the cell before loses it, the one after
/// gains it.
void flow(std::vector<double>& acc, const Axis& axis, int line, int p, int stride, int k,
          double q) {
  if (p > 0) acc[static_cast<std::size_t>(stride) * axis.cell(line, p - 1) + k] -= q;
  if (p < axis.length()) acc[static_cast<std::size_t>(stride) * axis.cell(line, p) + k] += q;
}

/// What the edges of a chunk's lines let in and out (added to the balance in chunk order).
struct EdgeSums {
  double mass_in = 0.0, energy_in = 0.0, mass_out = 0.0, energy_out = 0.0;
};

/// The extensive sums of cells [c0, c1) before the sweep's fluxes.
void load_sums(const hydro::Material& mat, const hydro::MaterialField& f, MaterialSums& w_k, int c0,
               int c1) {
  const int nx = mat.nxv();
  for (int c = c0; c < c1; ++c) {
    w_k.vol[c] = f.vol[c];
    w_k.mass[c] = f.mass[c];
    w_k.e[c] = f.mass[c] * f.e[c];
    for (int k = 0; k < 6; ++k) w_k.s[6 * c + k] = f.vol[c] * f.s[6 * c + k];
    for (int r = 0; r < nx; ++r) {
      const double weight = mat.vars[r].advect == Advect::kVolume ? f.vol[c] : f.mass[c];
      const auto at = static_cast<std::size_t>(nx) * c + r;
      w_k.xv[at] = weight * f.xv[at];
    }
  }
}

void fluxes(State2d& s, int k_mat, const hydro::Material& mat, hydro::MaterialField& f,
            MaterialSums& w_k, const Axis& axis, const Remap2dOptions& options, Remap2dWork& w) {
  const int nx = mat.nxv(), n = axis.length(), nr = s.mesh.nr;
  for_rows(options.pool, s.mesh.nz,
           [&](int, int j0, int j1) { load_sums(mat, f, w_k, j0 * nr, j1 * nr); });
  // every line moves its own cells' sums through its own faces: the lines run on the pool
  std::vector<EdgeSums> edges(static_cast<std::size_t>(line_chunks(axis.lines())));
  for_line_chunks(options.pool, axis.lines(), [&](int chunk, int l0, int l1) {
    EdgeSums& edge = edges[chunk];
    for (int line = l0; line < l1; ++line)
      for (int p = 0; p <= n; ++p) {
        const int face = axis.face(line, p);
        const double fv = w_k.face_vol[face];
        if (fv == 0.0) continue;
        const Donor d = donor_of(s, w, f, axis, line, p, fv);
        const hydro::BoundarySide& side = options.edges[edge_index(axis.along_r, p)];
        const bool inflow = d.exterior && side.kind == hydro::BoundaryKind::kInflow;
        if (inflow && side.material != k_mat) continue;  // partition_sweep gives it nothing
        const double rho = inflow ? side.rho : value(d, f.rho.data(), 1, 0);
        const double e = inflow ? side.e : value(d, f.e.data(), 1, 0);
        const double mflux = rho * fv;
        flow(w_k.vol, axis, line, p, 1, 0, fv);
        flow(w_k.mass, axis, line, p, 1, 0, mflux);
        flow(w_k.e, axis, line, p, 1, 0, mflux * e);
        w.face_mass[face] += mflux;
        for (int k = 0; k < 6; ++k) {
          const double sv = inflow ? 0.0 : value(d, f.s.data(), 6, k);
          flow(w_k.s, axis, line, p, 6, k, sv * fv);
        }
        for (int r = 0; r < nx; ++r) {
          const double xv = inflow ? side.xv[r] : value(d, f.xv.data(), nx, r);
          flow(w_k.xv, axis, line, p, nx, r,
               xv * (mat.vars[r].advect == Advect::kVolume ? fv : mflux));
        }
        if (p == 0 || p == n) {  // enters or leaves the mesh
          if (d.exterior) {
            edge.mass_in += std::abs(mflux);
            edge.energy_in += std::abs(mflux) * e;
          } else {
            edge.mass_out += std::abs(mflux);
            edge.energy_out += std::abs(mflux) * e;
          }
        }
      }
  });
  for (const EdgeSums& e : edges) {
    s.balance.mass_in += e.mass_in;
    s.balance.energy_in += e.energy_in;
    s.balance.mass_out += e.mass_out;
    s.balance.energy_out += e.energy_out;
  }
}

/// The new state of the cells of lines [l0, l1) from the sweep's sums; what they remove and
/// discard is added to `sums`.
void update_lines(State2d& s, const std::vector<hydro::Material>& materials, const Axis& axis,
                  const Remap2dOptions& options, Remap2dWork& w, bool last, int l0, int l1,
                  ChunkSums2d& sums) {
  const double vf_min = options.vf_min;
  const RzMesh& m = s.mesh;
  const int nm = static_cast<int>(materials.size());
  const std::vector<double>& dv = axis.along_r ? w.dv_r : w.dv_z;
  for (int line = l0; line < l1; ++line)
    for (int p = 0; p < axis.length(); ++p) {
      const int c = axis.cell(line, p);
      const int i = axis.along_r ? p : line, j = axis.along_r ? line : p;
      const double v = last ? m.cell_volume(i, j)
                            : w.v_cur[c] - dv[axis.face(line, p + 1)] + dv[axis.face(line, p)];
      w.v_cur[c] = v;
      const double threshold = last ? vf_min * v : 0.0;
      double filled = 0.0;
      for (int k = 0; k < nm; ++k) {
        MaterialSums& a = w.mats[k];
        if (a.vol[c] > threshold && a.mass[c] > 0.0) {
          filled += a.vol[c];
          continue;
        }
        if (a.mass[c] != 0.0 || a.vol[c] != 0.0) {  // a sliver: removed, counted
          sums.mass_removed += a.mass[c];
          sums.energy_removed += a.e[c];
        }
        a.vol[c] = 0.0;
        a.mass[c] = 0.0;
      }
      // the last sweep, round-off: an overfull cell is scaled into its volume, a gap below
      // 1e-9 closed
      double scale = 1.0;
      if (last && (filled > v || (filled > 0.0 && v - filled < 1e-9 * v))) scale = v / filled;
      for (int k = 0; k < nm; ++k) {
        const hydro::Material& mat = materials[k];
        hydro::MaterialField& f = s.mats[k];
        MaterialSums& a = w.mats[k];
        const int nx = mat.nxv();
        const bool had = f.vol[c] > 0.0;
        if (!(a.vol[c] > 0.0)) {
          f.vol[c] = f.mass[c] = f.rho[c] = f.e[c] = 0.0;
          f.p[c] = f.T[c] = f.cs[c] = f.usm[c] = 0.0;
          for (int q = 0; q < 6; ++q) f.s[6 * c + q] = 0.0;
          for (int r = 0; r < nx; ++r) f.xv[static_cast<std::size_t>(nx) * c + r] = 0.0;
          continue;
        }
        const double vol = a.vol[c], mass = a.mass[c];
        for (int q = 0; q < 6; ++q) f.s[6 * c + q] = a.s[6 * c + q] / vol;
        for (int r = 0; r < nx; ++r) {
          const auto at = static_cast<std::size_t>(nx) * c + r;
          const Advect adv = mat.vars[r].advect;
          if (adv == Advect::kNone && had) continue;  // keeps its value
          f.xv[at] = a.xv[at] / (adv == Advect::kVolume ? vol : mass);
        }
        f.vol[c] = vol * scale;
        f.mass[c] = mass;
        f.rho[c] = mass / f.vol[c];
        f.e[c] = a.e[c] / mass;
      }
      if (last && options.mf_min > 0.0)
        discard_traces(s, materials, c, options.mf_min, sums.discards);
    }
}

}  // namespace

void material_sweep(State2d& s, const std::vector<hydro::Material>& materials, const Axis& axis,
                    const Remap2dOptions& options, Remap2dWork& w, bool last) {
  const int nm = static_cast<int>(materials.size());
  for_line_chunks(options.pool, axis.lines(), [&](int, int l0, int l1) {
    for (int line = l0; line < l1; ++line)  // this sweep's faces (the only ones it reads)
      for (int p = 0; p <= axis.length(); ++p) w.face_mass[axis.face(line, p)] = 0.0;
  });
  for (int k = 0; k < nm; ++k) fluxes(s, k, materials[k], s.mats[k], w.mats[k], axis, options, w);
  // every cell from its own sums: the lines run on the pool, each chunk summing what it
  // removes and discards, added in chunk order
  std::vector<ChunkSums2d>& parts = w.chunk_sums(line_chunks(axis.lines()));
  for_line_chunks(options.pool, axis.lines(), [&](int chunk, int l0, int l1) {
    update_lines(s, materials, axis, options, w, last, l0, l1, parts[chunk]);
  });
  for (const ChunkSums2d& part : parts) {
    s.balance.mass_removed += part.mass_removed;
    s.balance.energy_removed += part.energy_removed;
    w.discards.count += part.discards.count;
    w.discards.mass += part.discards.mass;
    w.discards.energy += part.discards.energy;
  }
}

}  // namespace ver::hydro2d
