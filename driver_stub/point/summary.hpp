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
  // provenance (set by the tool; empty: not written)
  std::string version;       // "0.1.0 (commit abc)"
  std::string command_line;  // as called
  std::string vp_data;       // the VP_data file of the material
};

std::string summary_json(const Summary& s);
std::string summary_text(const Summary& s);

}  // namespace ver::point
