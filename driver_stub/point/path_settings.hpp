// The settings of a path file (`key = value` lines): sub-step and iteration controls and model
// levels. Each key has an allowed range that the error messages quote.
#pragma once

#include <string>
#include <string_view>

#include "driver_stub/point/path.hpp"

namespace ver::point {

enum class SettingOutcome { kApplied, kUnknownKey, kBadValue };

struct SettingResult {
  SettingOutcome outcome = SettingOutcome::kApplied;
  std::string message;  // for kBadValue: the value and the allowed range
};

/// Sets `key` (lower case) of `path` from the word `value`.
SettingResult apply_setting(Path& path, std::string_view key, std::string_view value);

/// Comma-separated list of the setting keys, for messages.
std::string setting_keys();

}  // namespace ver::point
