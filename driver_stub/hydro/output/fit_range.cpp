#include "driver_stub/hydro/output/fit_range.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "driver_stub/hydro/input/ui_keys.hpp"
#include "driver_stub/hydro/materials/ver_material.hpp"

namespace ver::hydro {

namespace {

constexpr double kKelvinPerEv = 11604.51812;
constexpr double kGPaPerDyn = 1e-10;

}  // namespace

std::vector<std::string> HostRangeCheck::scan(const Hydro& h) {
  std::vector<std::string> found;
  const State& s = h.state;
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < h.nmat(); ++k) {
    const Material& m = h.materials[k];
    const VerModel* ver = ver_model_of(*m.model);
    if (ver == nullptr) continue;
    int tet = -1;
    for (int r = 0; r < m.nxv(); ++r)
      if (m.vars[r].key == "TET") tet = r;
    const double rhos = ver->ui()[static_cast<std::size_t>(*ui_index("RHOS"))];
    const MaterialField& f = s.mats[k];
    for (int j = 0; j < s.cells; ++j) {
      if (!f.present(j)) continue;
      // rho2 ~ rho / (1 - theta), the gas mass neglected
      double compression = unknown;
      if (tet >= 0 && rhos > 0.0) {
        const double theta = f.xv[static_cast<std::size_t>(m.nxv()) * j + tet];
        if (theta < 1.0) compression = f.rho[j] / (1.0 - theta) / rhos;
      }
      const FitState state{f.p[j] * kGPaPerDyn, unknown, unknown, f.T[j] * kKelvinPerEv,
                           compression};
      fit_excursions(state, [&](FitKind kind, double value) {
        bool& said = said_[static_cast<std::size_t>(kind)];
        if (said) return;
        said = true;
        found.push_back(fmt::format("material {}, cell {} (x = {:.6g} cm) at t = {:.6g} s: {}",
                                    m.name, j, 0.5 * (s.x[j] + s.x[j + 1]), s.t,
                                    fit_warning(kind, value)));
      });
    }
  }
  warnings_.insert(warnings_.end(), found.begin(), found.end());
  return found;
}

}  // namespace ver::hydro
