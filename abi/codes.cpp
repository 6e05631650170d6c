#include "abi/codes.hpp"

#include "abi/ver_abi.h"

namespace ver::abi {

// The per-cell codes of the header are the core's status values.
static_assert(VER_CELL_OK == static_cast<int>(eos::EosStatus::kOk) &&
              VER_CELL_BAD_INPUT == static_cast<int>(eos::EosStatus::kBadInput) &&
              VER_EOS_CELL_FRACTION == static_cast<int>(eos::EosStatus::kFractionOutOfRange) &&
              VER_EOS_CELL_COLD_CURVE == static_cast<int>(eos::EosStatus::kBelowColdCurve) &&
              VER_EOS_CELL_NO_CONVERGENCE == static_cast<int>(eos::EosStatus::kNoConvergence) &&
              VER_EOS_CELL_IMAGINARY_CS == static_cast<int>(eos::EosStatus::kImaginarySoundSpeed) &&
              VER_EOS_CELL_OUT_OF_RANGE == static_cast<int>(eos::EosStatus::kOutOfRange));
static_assert(VER_CELL_BAD_INPUT == static_cast<int>(UpdateStatus::kBadInput) &&
              VER_DRV_CELL_EOS_FAILURE == static_cast<int>(UpdateStatus::kEosFailure) &&
              VER_DRV_CELL_NO_CONVERGENCE == static_cast<int>(UpdateStatus::kNoConvergence));

const char* describe_error(int code) {
  switch (code) {
    case VER_OK:
      return "no error";
    case VER_ERR_ARGUMENT:
      return "bad argument (NBLK <= 0, NX too small, DT < 0, a null pointer or a bad length)";
    case VER_ERR_INPUT:
      return "the VP_data file or the UI values fail the input checks";
    case VER_ERR_UNKNOWN_MATERIAL:
      return "the material name is not in the VP_data file";
    case VER_ERR_DECK_MISMATCH:
      return "deck R0/T0/CV disagree with VP_data RHO/rho0g/RHOS";
    case VER_ERR_LAYOUT:
      return "GC/DC/EC not filled by UINCHK/EOSVEI, or UI/DC changed since";
    case VER_ERR_BUFFER:
      return "a CHARACTER output argument is too short";
    case VER_ERR_STATE:
      return "invalid cell state (NaN, density <= 0, c or theta outside (0,1))";
    case VER_ERR_EOS_RANGE:
      return "cell state outside the EOS (e.g. energy below the cold curve)";
    case VER_ERR_NO_CONVERGENCE:
      return "an iteration reached its cap without converging";
    case VER_ERR_NONFINITE:
      return "a result was not finite; nothing was written";
    case VER_ERR_INTERNAL:
      return "internal error (out of memory or unexpected exception)";
    default:
      return nullptr;
  }
}

int eos_error_code(eos::EosStatus status) {
  switch (status) {
    case eos::EosStatus::kOk:
    case eos::EosStatus::kImaginarySoundSpeed:
      return VER_OK;
    case eos::EosStatus::kBadInput:
    case eos::EosStatus::kFractionOutOfRange:
      return VER_ERR_STATE;
    case eos::EosStatus::kBelowColdCurve:
    case eos::EosStatus::kNoEquilibrium:
    case eos::EosStatus::kOutOfRange:
      return VER_ERR_EOS_RANGE;
    case eos::EosStatus::kNoConvergence:
      return VER_ERR_NO_CONVERGENCE;
  }
  return VER_ERR_INTERNAL;
}

int update_error_code(UpdateStatus status) {
  switch (status) {
    case UpdateStatus::kOk:
      return VER_OK;
    case UpdateStatus::kBadInput:
      return VER_ERR_STATE;
    case UpdateStatus::kEosFailure:
      return VER_ERR_EOS_RANGE;
    case UpdateStatus::kNoConvergence:
      return VER_ERR_NO_CONVERGENCE;
  }
  return VER_ERR_INTERNAL;
}

}  // namespace ver::abi
