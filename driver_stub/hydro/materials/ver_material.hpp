// The VER material behind the host material interface (ver_material.cpp): its hooks' model.
#pragma once

#include "driver_stub/hydro/materials/host_material.hpp"
#include "driver_stub/hydro/materials/ver_model.hpp"

namespace ver::hydro {

/// The hooks' model of a VER material, null for another kind.
const VerModel* ver_model_of(const HostMaterial& m);

}  // namespace ver::hydro
