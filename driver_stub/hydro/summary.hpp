// The JSON summary of a run: deck, mode, mesh, cycles, wall time, step range, mass and energy
// balance, hook calls and iterations, the theta range, the profiles written and the status.
#pragma once

#include <filesystem>
#include <string>

#include "driver_stub/hydro/hydro.hpp"
#include "driver_stub/hydro/restart.hpp"

namespace ver::hydro {

std::string summary_json(const Hydro& h, const RunBook& book, double wall_seconds,
                         const std::string& status);

}  // namespace ver::hydro
