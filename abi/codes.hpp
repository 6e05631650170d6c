// The ABI's error codes (IERR) and per-cell codes (IST), and their relation to the statuses
// of the C++ core.
#pragma once

#include "eos_module/status.hpp"
#include "ep_module/update.hpp"

namespace ver::abi {

/// One-line description of an IERR code; nullptr for an unknown code.
const char* describe_error(int code);

/// IST of an EOS cell is the EosStatus value; the block's IERR for a failed cell:
int eos_error_code(eos::EosStatus status);

/// IST of a VERDRV cell is the UpdateStatus value; the block's IERR for a failed cell:
int update_error_code(UpdateStatus status);

/// True for the statuses whose outputs are written (kOk and the kImaginarySoundSpeed warning).
inline bool eos_written(eos::EosStatus s) {
  return s == eos::EosStatus::kOk || s == eos::EosStatus::kImaginarySoundSpeed;
}

}  // namespace ver::abi
