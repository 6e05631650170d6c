// The tool's once-per-kind warning on stderr when a state leaves the range the model was fitted
// for (the envelope: driver_stub/hydro/output/fit_envelope.hpp, shared with the host's check;
// docs/eos.md, section "Range of the fit").
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "driver_stub/hydro/output/fit_envelope.hpp"
#include "eos_module/mixture.hpp"

namespace ver::cli {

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
  std::string command_;
  std::array<bool, hydro::kFitKinds> said_{};
  int outside_ = 0;
};

}  // namespace ver::cli
