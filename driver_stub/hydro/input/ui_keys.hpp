// The names of the UI slots of the VER model (ver_abi.h), so that the deck's `matep ... VER`
// line can override any of them by name ("matep 2 VER SAND RHO = 0.4 HEATX = 1").
#pragma once

#include <optional>
#include <string_view>

namespace ver::hydro {

/// The 1-based UI index of VP_data key `name` (case-insensitive), if it is one.
std::optional<int> ui_index(std::string_view name);

/// The key names joined by ", " (for messages).
std::string_view ui_key_list();

}  // namespace ver::hydro
