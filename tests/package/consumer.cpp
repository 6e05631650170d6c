// Reads the installed VP_data, builds the report's sand and checks its reference state.
#include <cmath>
#include <cstdio>
#include <string>

#include "eos_module/mixture.hpp"
#include "ep_module/material.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer VP_DATA\n");
    return 2;
  }
  const ver::MaterialResult r = ver::load_material(argv[1], "sand");
  if (!r.material) {
    std::fprintf(stderr, "%s\n", ver::format_all(r.errors).c_str());
    return 1;
  }
  const ver::Material& m = *r.material;
  const auto point = ver::eos::energy_form(m.eos, m.input[ver::Key::RHO], 0.0, m.initial_isv());
  std::printf("rho0g = %.12g g/cm3, p = %.12g GPa, T = %.12g K\n", m.dc.rho0g, point.mix.p,
              point.mix.T);
  const bool ok = point.status == ver::eos::EosStatus::kOk &&
                  std::abs(point.mix.p - 1e-4) < 1e-12 && std::abs(point.mix.T - 293.0) < 1e-9;
  return ok ? 0 : 1;
}
