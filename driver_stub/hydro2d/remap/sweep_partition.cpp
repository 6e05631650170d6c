#include "driver_stub/hydro2d/remap/sweep_partition.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "driver_stub/hydro2d/remap/lvira.hpp"
#include "driver_stub/hydro2d/remap/onion_skin.hpp"

namespace ver::hydro2d {

namespace {

constexpr double kVoidMin = 1e-12;   // a smaller void fraction is round-off: no void component
constexpr double kThinStrip = 1e-9;  // a strip below this part of the cell may clip to nothing

/// The volume fraction of component `comp` (a material, or the void: comp = nm) in cell c.
double fraction(const State2d& s, const Remap2dWork& w, int comp, int c) {
  const int nm = static_cast<int>(s.mats.size());
  if (comp < nm) return s.mats[comp].vol[c] / w.v_cur[c];
  double filled = 0.0;
  for (const auto& f : s.mats) filled += f.vol[c];
  return std::max(0.0, 1.0 - filled / w.v_cur[c]);
}

/// Youngs' normal of component comp in cell (i, j): beyond the mesh's edges the edge cell's
/// fraction (no gradient across an edge or the axis), at a mirrored centre.
Line normal_of(const State2d& s, const Remap2dWork& w, int comp, int i, int j, bool lvira,
               Remap2dReport& report) {
  const RzMesh& m = s.mesh;
  double f[3][3], rc[3], zc[3];
  int ic[3], jc[3];
  for (int a = 0; a < 3; ++a) {
    const int ii = i - 1 + a, jj = j - 1 + a;
    ic[a] = std::clamp(ii, 0, m.nr - 1);
    jc[a] = std::clamp(jj, 0, m.nz - 1);
    rc[a] = 0.5 * (m.r[ic[a]] + m.r[ic[a] + 1]) + (ii - ic[a]) * (m.r[ic[a] + 1] - m.r[ic[a]]);
    zc[a] = 0.5 * (m.z[jc[a]] + m.z[jc[a] + 1]) + (jj - jc[a]) * (m.z[jc[a] + 1] - m.z[jc[a]]);
  }
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) f[b][a] = fraction(s, w, comp, m.cell(ic[a], jc[b]));
  const Line youngs = youngs_normal(f, rc, zc);
  if (!lvira) return youngs;
  Stencil st;
  st.r_origin = m.r[i];
  for (int a = 0; a < 3; ++a) {
    st.r0[a] = m.r[ic[a]] - m.r[i];
    st.r1[a] = m.r[ic[a] + 1] - m.r[i];
    st.z0[a] = m.z[jc[a]] - m.z[j];
    st.z1[a] = m.z[jc[a] + 1] - m.z[j];
  }
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      st.f[b][a] = f[b][a];
      st.used[b][a] = ic[a] == i - 1 + a && jc[b] == j - 1 + b;
    }
  int iterations = 0;
  const Line refined = lvira_normal(s.mesh.geometry, st, youngs, iterations);
  report.lvira_iterations_max = std::max(report.lvira_iterations_max, iterations);
  if (iterations >= kLviraMaxIterations) ++report.lvira_unconverged;
  return refined;
}

/// Scales a component's two strips to what it holds; the excess of each side goes to the
/// components with room left, by their room (repeated while one overflows).
void share_excess(int count, const double* avail, double* left, double* right) {
  bool full[kMaxComponents] = {};
  for (int pass = 0; pass <= count; ++pass) {
    double excess_l = 0.0, excess_r = 0.0;
    for (int q = 0; q < count; ++q) {
      const double out = left[q] + right[q];
      if (!(out > avail[q])) continue;
      const double keep = avail[q] / out;
      excess_l += left[q] * (1.0 - keep);
      excess_r += right[q] * (1.0 - keep);
      left[q] *= keep;
      right[q] *= keep;
      full[q] = true;
    }
    if (excess_l == 0.0 && excess_r == 0.0) return;
    double room = 0.0;
    for (int q = 0; q < count; ++q)
      if (!full[q]) room += std::max(avail[q] - left[q] - right[q], 0.0);
    if (!(room > 0.0)) return;  // the content is all taken: the rest (round-off) is void
    for (int q = 0; q < count; ++q) {
      if (full[q]) continue;
      const double share = std::max(avail[q] - left[q] - right[q], 0.0) / room;
      left[q] += excess_l * share;
      right[q] += excess_r * share;
    }
  }
}

void fail(Remap2dReport& report, int cell, std::string reason) {
  report.failure.failed = true;
  report.failure.cell = cell;
  report.failure.reason = std::move(reason);
}

/// The face volumes of one line's cells (the donors inside the mesh); false with `report`'s
/// failure set when a cell cannot give them.
bool partition_line(const State2d& s, const Axis& axis, const Remap2dOptions& options,
                    Remap2dWork& w, Remap2dReport& report, int line) {
  const RzMesh& m = s.mesh;
  const Geometry g = m.geometry;
  const int nm = static_cast<int>(s.mats.size());
  const std::vector<double>& dv = axis.along_r ? w.dv_r : w.dv_z;
  int comp[kMaxComponents];
  double avail[kMaxComponents], target[kMaxComponents], left[kMaxComponents], right[kMaxComponents];
  Line normal[kMaxComponents];
  for (int p = 0; p < axis.length(); ++p) {
    const int c = axis.cell(line, p);
    const int fl = axis.face(line, p), fr = axis.face(line, p + 1);
    const int i = axis.along_r ? p : line, j = axis.along_r ? line : p;
    const double width = axis.along_r ? m.r[i + 1] - m.r[i] : m.z[j + 1] - m.z[j];
    double wl = 0.0, wr = 0.0;
    if (!face_shift(m, axis, line, p, dv[fl], wl) ||
        !face_shift(m, axis, line, p + 1, dv[fr], wr)) {
      fail(report, c, "a face of the moved cell crosses the axis");
      return false;
    }
    const double kept = std::min(width, width + wr) - std::max(0.0, wl);
    if (!(kept > 0.0)) {
      fail(report, c,
           fmt::format("the moved cell left its fixed cell along {} (overlap {:.3g} cm)",
                       axis.along_r ? "r" : "z", kept));
      return false;
    }
    const double out_r = std::max(dv[fr], 0.0), out_l = std::max(-dv[fl], 0.0);
    if (out_r == 0.0 && out_l == 0.0) continue;
    int count = 0;
    double filled = 0.0;
    for (int k = 0; k < nm; ++k) {
      const double v = s.mats[k].vol[c];
      if (!(v > 0.0)) continue;
      comp[count] = k;
      avail[count++] = v;
      filled += v;
    }
    const double content = w.v_cur[c];
    if (content - filled > kVoidMin * content) {
      comp[count] = nm;
      avail[count++] = content - filled;
    }
    if (count == 0 || !(out_r + out_l < content)) {
      fail(report, c,
           fmt::format("the outflow {:.3g} cm3 exceeds the cell's content {:.3g} cm3",
                       out_r + out_l, content));
      return false;
    }
    if (count == 1) {
      left[0] = out_l;
      right[0] = out_r;
    } else {
      // the donor's rectangle and strips in coordinates from its fixed lower corner
      const double dr = m.r[i + 1] - m.r[i], dz = m.z[j + 1] - m.z[j], r0 = m.r[i];
      const Polygon rect =
          axis.along_r ? rectangle(wl, dr + wr, 0.0, dz) : rectangle(0.0, dr, wl, dz + wr);
      const double v_rect = polygon_volume(g, rect, r0);
      for (int q = 0; q < count; ++q) {
        target[q] = avail[q] / content * v_rect;
        if (q + 1 < count) normal[q] = normal_of(s, w, comp[q], i, j, options.lvira, report);
      }
      const CellInterfaces cut = reconstruct(g, rect, r0, count, target, normal);
      report.cuts += count - 1;
      report.cut_iterations_max = std::max(report.cut_iterations_max, cut.iterations);
      report.cut_failures += cut.failures;
      for (const bool at_right : {true, false}) {
        double* out = at_right ? right : left;
        const double want = at_right ? out_r : out_l;
        std::fill(out, out + count, 0.0);
        if (want == 0.0) continue;
        const Polygon strip =
            axis.along_r
                ? (at_right ? rectangle(dr, dr + wr, 0.0, dz) : rectangle(wl, 0.0, 0.0, dz))
                : (at_right ? rectangle(0.0, dr, dz, dz + wr) : rectangle(0.0, dr, wl, 0.0));
        region_volumes(g, strip, r0, cut, out);
        double sum = 0.0;
        for (int q = 0; q < count; ++q) sum += out[q];
        if (!(sum > 0.0) && want <= kThinStrip * content) {
          // a strip so thin that its clipped parts round to nothing: by the content
          for (int q = 0; q < count; ++q) out[q] = avail[q];
          sum = content;
        }
        if (!(sum > 0.0)) {
          fail(report, c, "an empty flux strip");
          return false;
        }
        for (int q = 0; q < count; ++q) out[q] *= want / sum;  // the face's volume exactly
      }
      share_excess(count, avail, left, right);
    }
    for (int q = 0; q < count; ++q) {
      if (comp[q] == nm) continue;  // the void is the unfilled part
      MaterialSums& sums = w.mats[comp[q]];
      sums.face_vol[fr] += right[q];
      sums.face_vol[fl] -= left[q];
    }
  }
  return true;
}

}  // namespace

bool partition_sweep(const State2d& s, const Axis& axis, const Remap2dOptions& options,
                     Remap2dWork& w, Remap2dReport& report) {
  const int nm = static_cast<int>(s.mats.size());
  const std::vector<double>& dv = axis.along_r ? w.dv_r : w.dv_z;
  // every line writes its own faces only (zeroed first: the other direction's faces are not
  // read in this sweep), so the lines run on the pool; each chunk counts into its own report,
  // merged in chunk order (a failure: the first chunk's)
  std::vector<Remap2dReport> parts(static_cast<std::size_t>(line_chunks(axis.lines())));
  for_line_chunks(options.pool, axis.lines(), [&](int k, int l0, int l1) {
    for (auto& sums : w.mats)
      for (int line = l0; line < l1; ++line)
        for (int p = 0; p <= axis.length(); ++p) sums.face_vol[axis.face(line, p)] = 0.0;
    for (int line = l0; line < l1; ++line)
      if (!partition_line(s, axis, options, w, parts[k], line)) return;
  });
  for (const Remap2dReport& part : parts) {
    if (part.failure.failed) {
      report.failure = part.failure;
      return false;
    }
    report.cuts += part.cuts;
    report.cut_iterations_max = std::max(report.cut_iterations_max, part.cut_iterations_max);
    report.cut_failures += part.cut_failures;
    report.lvira_iterations_max = std::max(report.lvira_iterations_max, part.lvira_iterations_max);
    report.lvira_unconverged += part.lvira_unconverged;
  }
  // exterior donors: what an edge brings in
  for (int line = 0; line < axis.lines(); ++line)
    for (const int p : {0, axis.length()}) {
      const int face = axis.face(line, p);
      const double in = p == 0 ? dv[face] : -dv[face];
      if (!(in > 0.0)) continue;
      const hydro::BoundarySide& side = options.edges[edge_index(axis.along_r, p)];
      const double sign = p == 0 ? 1.0 : -1.0;
      if (side.kind == hydro::BoundaryKind::kInflow) {
        w.mats[side.material].face_vol[face] += sign * in;
      } else if (side.kind != hydro::BoundaryKind::kFree) {  // the edge cell's content
        const int c = axis.cell(line, p == 0 ? 0 : axis.length() - 1);
        for (int k = 0; k < nm; ++k)
          if (s.mats[k].vol[c] > 0.0)
            w.mats[k].face_vol[face] += sign * in * s.mats[k].vol[c] / w.v_cur[c];
      }
    }
  return true;
}

}  // namespace ver::hydro2d
