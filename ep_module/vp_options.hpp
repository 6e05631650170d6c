// Optional VP_data keys: the model levels and solver controls of a material (docs/vp_data.md).
// Each has a default, so rows written for the report's 27 keys keep their meaning.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "ep_module/derived.hpp"
#include "ep_module/model_levels.hpp"

namespace ver {

enum class OptionKey : std::size_t { STRENGTH, HEATX, COMPACT, YFIT, NTOL, NMAXIT, FRAME };
inline constexpr std::size_t kOptionCount = 7;

struct OptionInfo {
  OptionKey key;
  std::string_view name;
  std::string_view meaning;  // includes the allowed values and the default
};

inline constexpr std::array<OptionInfo, kOptionCount> kOptions{{
    {OptionKey::STRENGTH, "STRENGTH", "strength of the solid: 1 on (default), 0 off"},
    {OptionKey::HEATX, "HEATX",
     "heat exchange: 0 kinetic (default), 1 adiabatic phases, 2 instantaneous temperature "
     "equilibrium"},
    {OptionKey::COMPACT, "COMPACT",
     "compaction: 0 kinetic (default), 1 instantaneous pressure equilibrium"},
    {OptionKey::YFIT, "YFIT",
     "form of eq. 17 for the yield fit: 0 as printed (default), 1 self-consistent"},
    {OptionKey::NTOL, "NTOL", "tolerance of every Newton iteration, in (0, 1e-3], default 1e-13"},
    {OptionKey::NMAXIT, "NMAXIT",
     "iteration cap of every Newton iteration, integer in [1, 1000], "
     "default 60"},
    {OptionKey::FRAME, "FRAME",
     "entropy of the kinetic solves: 0 at S_n (default), 1 at the step's end state (costlier)"},
}};

struct MaterialOptions {
  ModelLevels levels;
  YieldFitForm fit = YieldFitForm::kAsPrinted;
};

/// The option named `upper` (upper case), if any.
std::optional<OptionKey> find_option(std::string_view upper);

/// Sets `key` to `value` in `options`; returns an error message (allowed values) when invalid.
std::optional<std::string> apply_option(OptionKey key, double value, MaterialOptions& options);

/// "STRENGTH, HEATX, ..." for messages.
std::string all_option_names();

}  // namespace ver
