// The range of states the model was fitted for (docs/eos.md, section "Range of the fit") and
// the once-per-kind warning the tool prints on stderr when a state leaves it.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "eos_module/mixture.hpp"

namespace ver::cli {

/// The envelope of the report's calibration runs (the plate-impact series 0.5 .. 9 km/s and
/// the PTE Hugoniot to 60 GPa), model units.
struct FitRange {
  static constexpr double kMaxPressure = 60.0;         // GPa, mixture p
  static constexpr double kMaxSolidCompression = 1.9;  // rho2 / rho0s
  static constexpr double kMinTemperature = 1.0;       // K, either phase
  static constexpr double kMaxGasTemperature = 1e8;    // K, T1
  static constexpr double kMaxSolidTemperature = 1e5;  // K, T2
};

/// Prints "ver CMD: warning: WHERE: WHAT = VALUE is outside the range the model was fitted for
/// (LIMIT; docs/eos.md)" once per kind of excursion; counts the states outside.
class RangeWarnings {
 public:
  explicit RangeWarnings(std::string command) : command_(std::move(command)) {}

  /// Checks a state (status ok) of a material with reference solid density rho0s; `where`
  /// names it in the warning ("row 12", "point 150 (p = 80 GPa)").
  void check(const eos::MixturePoint& point, double rho0s, std::string_view where);
  /// The same from the numbers: p GPa, T1 and T2 K, rho2 and rho0s g/cm3.
  void check(double p, double T1, double T2, double rho2, double rho0s, std::string_view where);

  int outside() const { return outside_; }

 private:
  enum Kind { kPressure, kCompression, kGasHot, kSolidHot, kCold, kKinds };
  void warn(Kind kind, std::string_view where, std::string_view what, double value,
            std::string_view unit, std::string_view limit);

  std::string command_;
  std::array<bool, kKinds> said_{};
  int outside_ = 0;
};

}  // namespace ver::cli
