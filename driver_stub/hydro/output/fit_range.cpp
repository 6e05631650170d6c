#include "driver_stub/hydro/output/fit_range.hpp"

#include <fmt/format.h>

#include "driver_stub/hydro/input/ui_keys.hpp"
#include "driver_stub/hydro/materials/ver_material.hpp"

namespace ver::hydro {

namespace {

// The envelope of the report's calibration runs, as the tool's (driver_stub/cli/fit_range.hpp).
constexpr double kMaxPressure = 6e11;         // dyn/cm2 (60 GPa)
constexpr double kMaxTemperatureK = 1e8;      // K, mixture (T1 + T2) / 2 of the host
constexpr double kMaxSolidCompression = 1.9;  // rho2 / rho0s, rho2 ~ rho / (1 - theta)
constexpr double kKelvinPerEv = 11604.51812;

}  // namespace

std::vector<std::string> HostRangeCheck::scan(const Hydro& h) {
  std::vector<std::string> found;
  const State& s = h.state;
  for (int k = 0; k < h.nmat(); ++k) {
    const Material& m = h.materials[k];
    const VerModel* ver = ver_model_of(*m.model);
    if (ver == nullptr) continue;
    int tet = -1;
    for (int r = 0; r < m.nxv(); ++r)
      if (m.vars[r].key == "TET") tet = r;
    const double rhos = ver->ui()[static_cast<std::size_t>(*ui_index("RHOS"))];
    const MaterialField& f = s.mats[k];
    const auto say = [&](int kind, int j, std::string_view what, double value,
                         std::string_view limit) {
      if (said_[kind]) return;
      said_[kind] = true;
      found.push_back(fmt::format(
          "material {}, cell {} (x = {:.6g} cm) at t = {:.6g} s: {} = {:.6g} is outside the "
          "range the model was fitted for ({}; docs/eos.md, range of the fit)",
          m.name, j, 0.5 * (s.x[j] + s.x[j + 1]), s.t, what, value, limit));
    };
    for (int j = 0; j < s.cells; ++j) {
      if (!f.present(j)) continue;
      if (f.p[j] > kMaxPressure) say(0, j, "p (GPa)", f.p[j] * 1e-10, "p <= 60 GPa");
      if (f.T[j] * kKelvinPerEv > kMaxTemperatureK)
        say(1, j, "T (K)", f.T[j] * kKelvinPerEv, "mixture T <= 1e8 K");
      if (tet >= 0 && rhos > 0.0) {
        const double theta = f.xv[static_cast<std::size_t>(m.nxv()) * j + tet];
        const double compression = f.rho[j] / (1.0 - theta) / rhos;
        if (theta < 1.0 && compression > kMaxSolidCompression)
          say(2, j, "rho2 / rho0s", compression, "solid compression <= 1.9");
      }
    }
  }
  warnings_.insert(warnings_.end(), found.begin(), found.end());
  return found;
}

}  // namespace ver::hydro
