// The built-in host material kinds (registry.cpp, one line each).
#pragma once

#include <vector>

namespace ver::hydro {

class MaterialKind;

/// The built-in kinds in the order of registry.cpp.
std::vector<const MaterialKind*> builtin_material_kinds();

}  // namespace ver::hydro
