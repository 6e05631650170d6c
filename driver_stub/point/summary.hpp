// The end-of-run summary of `ver point`: step counts, iteration maxima, entropy production and
// the energy balance computed from the written columns, as JSON or as text.
#pragma once

#include <string>

#include "driver_stub/point/energy_balance.hpp"
#include "driver_stub/point/integrator.hpp"

namespace ver::point {

struct Summary {
  std::string material;
  std::string path;  // file or "options"
  RunResult run;
  EnergyBalance balance;
};

std::string summary_json(const Summary& s);
std::string summary_text(const Summary& s);

}  // namespace ver::point
