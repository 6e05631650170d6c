#include "driver_stub/hydro2d/cycle/state_check2d.hpp"

#include <fmt/format.h>

#include <cmath>

#include "driver_stub/hydro2d/cycle/rows2d.hpp"

namespace ver::hydro2d {

namespace {

/// The first non-finite value of cells [c0, c1) in the order of a scan of the mesh material
/// by material (a material's density, energy, pressure or temperature).
Failure2d check_cells(const State2d& s, int c0, int c1) {
  for (int k = 0; k < static_cast<int>(s.mats.size()); ++k) {
    const hydro::MaterialField& f = s.mats[k];
    for (int c = c0; c < c1; ++c) {
      if (!f.present(c)) continue;
      if (!(std::isfinite(f.rho[c]) && std::isfinite(f.e[c]) && std::isfinite(f.p[c]) &&
            std::isfinite(f.T[c]))) {
        return hydro::failure_at(k, c, "a non-finite value in the state");
      }
    }
  }
  return {};
}

/// The first non-finite velocity of nodes [n0, n1).
Failure2d check_nodes(const State2d& s, int n0, int n1) {
  for (int n = n0; n < n1; ++n)
    if (!(std::isfinite(s.ur[n]) && std::isfinite(s.uz[n]))) {
      return hydro::failure_at(-1, -1, fmt::format("a non-finite velocity at node {}", n));
    }
  return {};
}

}  // namespace

Failure2d check_state2d(Host2d& h) {
  const State2d& s = h.state;
  const int nr = s.mesh.nr;
  std::vector<Failure2d>& found = h.work.chunk_failures;
  for_row_chunks(h, s.mesh.nz, [&](int chunk, int j0, int j1) {
    found[chunk] = check_cells(s, j0 * nr, j1 * nr);
  });
  Failure2d first;
  for (Failure2d& f : found) {
    if (f.failed && (!first.failed || f.material < first.material)) first = f;
    f = Failure2d{};
  }
  if (first.failed) return first;
  for_row_chunks(h, s.mesh.nz + 1, [&](int chunk, int j0, int j1) {
    found[chunk] = check_nodes(s, s.mesh.node(0, j0), s.mesh.node(0, j1));
  });
  return first_failure(found);
}

}  // namespace ver::hydro2d
