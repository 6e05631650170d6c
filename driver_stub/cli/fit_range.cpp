#include "driver_stub/cli/fit_range.hpp"

#include <fmt/format.h>

#include <limits>

namespace ver::cli {

void RangeWarnings::check(const eos::MixturePoint& point, double rho0s, std::string_view where) {
  if (point.status != eos::EosStatus::kOk) return;
  check(point.mix.p, point.gas.T, point.solid.T, point.phases.rho2, rho0s, where);
}

void RangeWarnings::check(double p, double T1, double T2, double rho2, double rho0s,
                          std::string_view where) {
  bool out = false;
  const hydro::FitState state{p, T1, T2, std::numeric_limits<double>::quiet_NaN(), rho2 / rho0s};
  hydro::fit_excursions(state, [&](hydro::FitKind kind, double value) {
    out = true;
    bool& said = said_[static_cast<std::size_t>(kind)];
    if (said) return;
    said = true;
    fmt::print(stderr, "ver {}: warning: {}: {}\n", command_, where,
               hydro::fit_warning(kind, value));
  });
  if (out) ++outside_;
}

}  // namespace ver::cli
