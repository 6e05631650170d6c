// The range of states the VER model was fitted for (docs/eos.md, "Range of the fit"), written
// once: the host checks its VER cells against it at every edit (fit_range.hpp), the tool's
// commands their states (driver_stub/cli/fit_range.hpp).
#pragma once

#include <cmath>
#include <string>

namespace ver::hydro {

/// The envelope of the report's calibration runs (the plate-impact series 0.5 .. 9 km/s and
/// the PTE Hugoniot to 60 GPa), model units.
struct FitEnvelope {
  static constexpr double kMaxPressure = 60.0;         // GPa, mixture p
  static constexpr double kMaxSolidCompression = 1.9;  // rho2 / rho0s
  static constexpr double kMinTemperature = 1.0;       // K, either phase
  static constexpr double kMaxGasTemperature = 1e8;    // K, T1 (and the mixture T)
  static constexpr double kMaxSolidTemperature = 1e5;  // K, T2
};

enum class FitKind { kPressure, kCompression, kGasHot, kSolidHot, kCold, kMixtureHot };
inline constexpr int kFitKinds = 6;

/// A state in model units; NaN for what the caller does not know (the host sees the mixture
/// temperature, not T1 and T2).
struct FitState {
  double p;            // GPa
  double T1, T2;       // K, the phases
  double T_mix;        // K, the mixture
  double compression;  // rho2 / rho0s
};

/// Calls out(kind, value) for every limit the state is beyond, in FitKind order (no
/// allocation).
template <class Out>
void fit_excursions(const FitState& s, Out&& out) {
  using E = FitEnvelope;
  if (s.p > E::kMaxPressure) out(FitKind::kPressure, s.p);
  if (std::isfinite(s.compression) && s.compression > E::kMaxSolidCompression)
    out(FitKind::kCompression, s.compression);
  if (s.T1 > E::kMaxGasTemperature) out(FitKind::kGasHot, s.T1);
  if (s.T2 > E::kMaxSolidTemperature) out(FitKind::kSolidHot, s.T2);
  const double cold = s.T2 < s.T1 ? s.T2 : s.T1;
  if (cold < E::kMinTemperature) out(FitKind::kCold, cold);
  if (s.T_mix > E::kMaxGasTemperature) out(FitKind::kMixtureHot, s.T_mix);
}

/// "p = 80 GPa is outside the range the model was fitted for (p <= 60 GPa, above the
/// compaction range; docs/eos.md, range of the fit)".
std::string fit_warning(FitKind kind, double value);

}  // namespace ver::hydro
