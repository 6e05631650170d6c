#include "driver_stub/hydro/cycle/diagnostics.hpp"

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/cycle/kick.hpp"

namespace ver::hydro {

Totals totals(const Hydro& h) {
  Totals t;
  const State& s = h.state;
  std::vector<double> cell_mass(static_cast<std::size_t>(s.cells), 0.0);
  for (const auto& f : s.mats)
    for (int j = 0; j < s.cells; ++j) {
      if (!f.present(j)) continue;
      t.mass += f.mass[j];
      t.internal += f.mass[j] * f.e[j];
      cell_mass[j] += f.mass[j];
    }
  const std::vector<double> u = velocity_now(h);
  for (int i = 0; i <= s.cells; ++i) {
    double m = 0.0;
    if (i > 0) m += 0.5 * cell_mass[i - 1];
    if (i < s.cells) m += 0.5 * cell_mass[i];
    t.kinetic += 0.5 * m * u[i] * u[i];
  }
  return t;
}

BalanceReport balance(const Hydro& h) {
  const State& s = h.state;
  const Balance& b = s.balance;
  BalanceReport r;
  r.now = totals(h);
  r.mass_error = (r.now.mass - s.initial_mass - b.mass_in + b.mass_out + b.mass_removed) /
                 std::max(s.initial_mass, 1e-300);
  const double e_now = r.now.internal + r.now.kinetic;
  const double scale = std::max(
      {std::abs(s.initial_energy), std::abs(b.boundary_work) + b.energy_in, r.now.kinetic, 1e-300});
  r.energy_error =
      (e_now - s.initial_energy - b.boundary_work - b.energy_in + b.energy_out + b.energy_removed) /
      scale;
  return r;
}

}  // namespace ver::hydro
