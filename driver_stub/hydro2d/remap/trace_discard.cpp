#include "driver_stub/hydro2d/remap/trace_discard.hpp"

namespace ver::hydro2d {

void discard_traces(State2d& s, const std::vector<hydro::Material>& materials, int c, double mf_min,
                    DiscardSums& sums) {
  const int nm = static_cast<int>(s.mats.size());
  double cell_mass = 0.0;
  for (const hydro::MaterialField& f : s.mats)
    if (f.present(c)) cell_mass += f.mass[c];
  bool trace[hydro::kMaxMaterials] = {};
  double m_trace = 0.0, e_trace = 0.0, v_trace = 0.0, m_rest = 0.0, v_rest = 0.0;
  int traces = 0;
  for (int k = 0; k < nm; ++k) {
    const hydro::MaterialField& f = s.mats[k];
    if (!f.present(c)) continue;
    if (is_trace(f.mass[c], cell_mass, mf_min)) {
      trace[k] = true;
      ++traces;
      m_trace += f.mass[c];
      e_trace += f.mass[c] * f.e[c];
      v_trace += f.vol[c];
    } else {
      m_rest += f.mass[c];
      v_rest += f.vol[c];
    }
  }
  if (traces == 0 || !(m_rest > 0.0)) return;
  // a cell that holds void (its unfilled part above 1e-12 of the cell: the mixed-cell rule's
  // threshold, driver_stub/hydro/cycle/volume_share.cpp) gives the trace's volume to its void,
  // so the other materials keep their densities
  const double v_cell = s.mesh.cell_volume(c % s.mesh.nr, c / s.mesh.nr);
  const bool to_void = v_cell - (v_rest + v_trace) > 1e-12 * v_cell;
  for (int k = 0; k < nm; ++k) {
    hydro::MaterialField& f = s.mats[k];
    if (!f.present(c)) continue;
    if (trace[k]) {
      f.vol[c] = f.mass[c] = f.rho[c] = f.e[c] = 0.0;
      f.p[c] = f.T[c] = f.cs[c] = f.usm[c] = 0.0;
      for (int q = 0; q < 6; ++q) f.s[6L * c + q] = 0.0;
      const int nx = materials[k].nxv();
      for (int r = 0; r < nx; ++r) f.xv[static_cast<std::size_t>(nx) * c + r] = 0.0;
      continue;
    }
    // the stress deviator and the extra variables are kept per volume and per mass
    const double by_mass = f.mass[c] / m_rest;
    const double energy = f.mass[c] * f.e[c] + e_trace * by_mass;
    if (!to_void) f.vol[c] += v_trace * (f.vol[c] / v_rest);
    f.mass[c] += m_trace * by_mass;
    f.rho[c] = f.mass[c] / f.vol[c];
    f.e[c] = energy / f.mass[c];
  }
  sums.count += traces;
  sums.mass += m_trace;
  sums.energy += e_trace;
}

}  // namespace ver::hydro2d
