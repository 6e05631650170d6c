#include "driver_stub/cli/fit_range.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ver::cli {

void RangeWarnings::warn(Kind kind, std::string_view where, std::string_view what, double value,
                         std::string_view unit, std::string_view limit) {
  if (said_[kind]) return;
  said_[kind] = true;
  fmt::print(stderr,
             "ver {}: warning: {}: {} = {:.6g} {} is outside the range the model was fitted for "
             "({}; docs/eos.md, range of the fit)\n",
             command_, where, what, value, unit, limit);
}

void RangeWarnings::check(const eos::MixturePoint& point, double rho0s, std::string_view where) {
  if (point.status != eos::EosStatus::kOk) return;
  check(point.mix.p, point.gas.T, point.solid.T, point.phases.rho2, rho0s, where);
}

void RangeWarnings::check(double p, double T1, double T2, double rho2, double rho0s,
                          std::string_view where) {
  bool out = false;
  const auto flag = [&](bool bad) {
    out = out || bad;
    return bad;
  };
  const double compression = rho2 / rho0s;
  if (flag(p > FitRange::kMaxPressure))
    warn(kPressure, where, "p", p, "GPa",
         fmt::format("p <= {} GPa, above the compaction range", FitRange::kMaxPressure));
  if (flag(std::isfinite(compression) && compression > FitRange::kMaxSolidCompression))
    warn(kCompression, where, "rho2 / rho0s", compression, "(solid compression)",
         fmt::format("rho2 / rho0s <= {}", FitRange::kMaxSolidCompression));
  if (flag(T1 > FitRange::kMaxGasTemperature))
    warn(kGasHot, where, "T1", T1, "K (gas)",
         fmt::format("T1 <= {:g} K", FitRange::kMaxGasTemperature));
  if (flag(T2 > FitRange::kMaxSolidTemperature))
    warn(kSolidHot, where, "T2", T2, "K (solid)",
         fmt::format("T2 <= {:g} K", FitRange::kMaxSolidTemperature));
  if (flag(std::min(T1, T2) < FitRange::kMinTemperature))
    warn(kCold, where, "min(T1, T2)", std::min(T1, T2), "K",
         fmt::format("T >= {} K", FitRange::kMinTemperature));
  if (out) ++outside_;
}

}  // namespace ver::cli
