#include "driver_stub/hydro/output/fit_envelope.hpp"

#include <fmt/format.h>

#include <string_view>

namespace ver::hydro {

std::string fit_warning(FitKind kind, double value) {
  using E = FitEnvelope;
  std::string_view what = "T", unit = "K (mixture)";
  std::string limit = fmt::format("mixture T <= {:g} K", E::kMaxGasTemperature);
  switch (kind) {
    case FitKind::kPressure:
      what = "p";
      unit = "GPa";
      limit = fmt::format("p <= {} GPa, above the compaction range", E::kMaxPressure);
      break;
    case FitKind::kCompression:
      what = "rho2 / rho0s";
      unit = "(solid compression)";
      limit = fmt::format("rho2 / rho0s <= {}", E::kMaxSolidCompression);
      break;
    case FitKind::kGasHot:
      what = "T1";
      unit = "K (gas)";
      limit = fmt::format("T1 <= {:g} K", E::kMaxGasTemperature);
      break;
    case FitKind::kSolidHot:
      what = "T2";
      unit = "K (solid)";
      limit = fmt::format("T2 <= {:g} K", E::kMaxSolidTemperature);
      break;
    case FitKind::kCold:
      what = "min(T1, T2)";
      unit = "K";
      limit = fmt::format("T >= {} K", E::kMinTemperature);
      break;
    case FitKind::kMixtureHot:
      break;
  }
  return fmt::format(
      "{} = {:.6g} {} is outside the range the model was fitted for ({}; docs/eos.md, range of "
      "the fit)",
      what, value, unit, limit);
}

}  // namespace ver::hydro
