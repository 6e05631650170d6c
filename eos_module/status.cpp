#include "eos_module/status.hpp"

namespace ver::eos {

const char* describe(EosStatus status) {
  switch (status) {
    case EosStatus::kOk:
      return "ok";
    case EosStatus::kBadInput:
      return "non-finite argument or non-positive density or temperature";
    case EosStatus::kFractionOutOfRange:
      return "mass or volume concentration outside (0, 1)";
    case EosStatus::kBelowColdCurve:
      return "energy below the zero-temperature limit of the EOS";
    case EosStatus::kNoConvergence:
      return "iteration cap reached without convergence";
    case EosStatus::kImaginarySoundSpeed:
      return "mechanically unstable state: (dp/drho)_S <= 0";
    case EosStatus::kNoEquilibrium:
      return "no equilibrium state for the given density and energy";
    case EosStatus::kOutOfRange:
      return "a phase temperature or derivative outside the range of double precision";
  }
  return "unknown status";
}

const char* name(EosStatus status) {
  switch (status) {
    case EosStatus::kOk:
      return "ok";
    case EosStatus::kBadInput:
      return "bad_input";
    case EosStatus::kFractionOutOfRange:
      return "fraction_out_of_range";
    case EosStatus::kBelowColdCurve:
      return "below_cold_curve";
    case EosStatus::kNoConvergence:
      return "no_convergence";
    case EosStatus::kImaginarySoundSpeed:
      return "imaginary_sound_speed";
    case EosStatus::kNoEquilibrium:
      return "no_equilibrium";
    case EosStatus::kOutOfRange:
      return "out_of_range";
  }
  return "unknown";
}

}  // namespace ver::eos
