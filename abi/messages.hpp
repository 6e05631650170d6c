// Messages to the host in the MIG style (ver_abi.h, A8): LOGMES (information), BOMBED (a
// physics call failed on some cells), FATERR (bad input). The host registers its routines
// with VERREG; until then (or for a null routine) messages go to stderr.
//
// The three routine addresses are the library's only mutable global state. They are atomics
// set by VERREG before the physics starts and only read afterwards, so calls from several
// threads are race-free; the host's routines themselves must be thread-safe.
#pragma once

#include <string_view>

#include "abi/ver_abi.h"

namespace ver::abi {

void set_messengers(ver_logmes_fn logmes, ver_bombed_fn bombed, ver_faterr_fn faterr) noexcept;

void log_message(std::string_view msg) noexcept;
void bombed(std::string_view msg) noexcept;
void fatal(std::string_view iam, std::string_view msg) noexcept;

}  // namespace ver::abi
