#include "driver_stub/hydro/materials/host_material.hpp"

#include <fmt/format.h>

namespace ver::hydro {

BlockFailure HostMaterial::eos_out_of_range(int bad, const EosIo& io) const {
  return block_failure(bad, fmt::format("{} EOS out of range at rho = {:.6g} g/cm3, e = {:.6g} "
                                        "erg/g",
                                        name_, io.rho[bad], io.e[bad]));
}

}  // namespace ver::hydro
