// Fortran CHARACTER arguments: a pointer and a hidden length, blank-padded, no NUL.
#pragma once

#include <optional>
#include <string_view>

#include "abi/ver_abi.h"

namespace ver::abi {

/// Longest CHARACTER input accepted (a larger hidden length is taken as a calling error).
inline constexpr ver_strlen kMaxInputLength = 1u << 16;

/// The text of a CHARACTER input without its trailing blanks and NULs (and, when
/// `trim_leading`, without leading blanks); nullopt for a null pointer with a non-zero
/// length or an absurd length.
std::optional<std::string_view> input_string(const char* text, ver_strlen length,
                                             bool trim_leading);

/// Copies `s` into a CHARACTER output of `length` characters and blank-pads it; false (and
/// nothing written) when it does not fit or `out` is null.
bool output_string(std::string_view s, char* out, ver_strlen length);

/// Copies as much of `s` as fits and blank-pads (for descriptions that may be truncated).
void output_truncated(std::string_view s, char* out, ver_strlen length);

}  // namespace ver::abi
