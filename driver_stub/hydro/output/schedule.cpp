#include "driver_stub/hydro/output/schedule.hpp"

#include <algorithm>
#include <cmath>

namespace ver::hydro {

std::vector<double> output_times(const Deck& deck) {
  const double tstop = deck.control.tstop;
  std::vector<double> t{0.0, tstop};
  const double dt = deck.control.edit_interval;
  if (dt > 0.0)
    for (int k = 1; k * dt < tstop * (1.0 - 1e-12) && k < 100000; ++k)
      t.push_back(static_cast<double>(k) * dt);
  for (const double e : deck.edit.times) t.push_back(e);
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (const double v : t)
    if (out.empty() || v - out.back() > 1e-12 * tstop) out.push_back(v);
  out.back() = tstop;
  return out;
}

}  // namespace ver::hydro
