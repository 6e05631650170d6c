// The P-alpha comparator behind the host material interface (p_alpha_material.cpp).
#pragma once

#include "driver_stub/hydro/materials/host_material.hpp"
#include "driver_stub/hydro/materials/p_alpha_input.hpp"

namespace ver::hydro {

/// The model and strength of a P-alpha material, null for another kind.
const PAlphaMaterial* p_alpha_of(const HostMaterial& m);

}  // namespace ver::hydro
