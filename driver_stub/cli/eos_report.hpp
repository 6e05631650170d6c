// Text and JSON reports of one EOS evaluation (ver eos).
#pragma once

#include <string>
#include <string_view>

#include "eos_module/mixture.hpp"
#include "eos_module/status.hpp"

namespace ver::cli {

struct EosReport {
  std::string material;
  std::string_view form;  // "energy", "temperature" or "pte"
  double rho_in = 0.0;    // g/cm3
  double given = 0.0;     // E (kJ/g) for the energy and PTE forms, T (K) for the temperature form
  eos::EosStatus status = eos::EosStatus::kOk;
  int iterations = 0;
  eos::MixtureIsv isv;  // the extra variables used (PTE: the equilibrium theta and chi)
  eos::MixturePoint point;
};

std::string report_text(const EosReport& report);
std::string report_json(const EosReport& report);

}  // namespace ver::cli
