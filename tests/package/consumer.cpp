// Reads the installed VP_data through the installed C++ API (api/ver.hpp, nothing else of the
// library) and checks the report's sand: its reference state (p0 = 1e-4 GPa, T = 293 K), one
// cell update at rest (no stress, no entropy production) and a point of its Hugoniot.
#include <cmath>
#include <cstdio>
#include <string>

#include "api/ver.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer VP_DATA\n");
    return 2;
  }
  std::string error;
  const auto sand = ver::api::Material::load(argv[1], "sand", &error);
  if (!sand) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const double rho0 = sand->parameter("RHO").value_or(0.0);
  ver::CeIsv isv = sand->initial_state();
  const ver::api::EosState point = sand->energy_form(rho0, 0.0, isv);
  std::printf("rho0 = %.12g g/cm3, p = %.12g GPa, T = %.12g K\n", rho0, point.p, point.T);
  ver::api::CellInput rest;
  rest.dt = 1e-3;
  rest.rho_new = rho0;
  rest.p_old = point.p;
  const ver::api::CellResult cell = sand->update(rest, isv);
  const auto shock = sand->hugoniot(ver::api::HugoniotKind::kMixture, 1.0, 2.0, 2);
  std::printf("update at rest: %s, |s11| = %.3g GPa; Hugoniot at 1 GPa: Us = %.6g km/s\n",
              cell.status.c_str(), std::abs(cell.s[0]), shock.empty() ? 0.0 : shock[0].Us);
  const bool ok = point.ok && std::abs(point.p - 1e-4) < 1e-12 &&
                  std::abs(point.T - 293.0) < 1e-9 && rho0 == 0.4 && cell.ok &&
                  std::abs(cell.s[0]) < 1e-12 && shock.size() == 2 && shock[0].ok &&
                  shock[0].p == 1.0 && shock[0].Us > shock[0].up && shock[0].rho > rho0;
  return ok ? 0 : 1;
}
