// The host's check of the VER materials against the range the model was fitted for
// (fit_envelope.hpp, docs/eos.md "Range of the fit"): at every edit, the first cell of each
// kind of excursion (pressure, mixture temperature, solid compression estimated from theta) is
// reported once, with its cell, position, time and value, on the log and in summary.json.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro/output/fit_envelope.hpp"

namespace ver::hydro {

class HostRangeCheck {
 public:
  /// Scans the VER materials' cells of the current state; returns the new warnings.
  std::vector<std::string> scan(const Hydro& h);
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::array<bool, kFitKinds> said_{};
  std::vector<std::string> warnings_;
};

}  // namespace ver::hydro
