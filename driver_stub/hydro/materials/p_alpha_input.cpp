#include "driver_stub/hydro/materials/p_alpha_input.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "abi/ver_abi.h"
#include "driver_stub/hydro/cycle/units.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/materials/host_messages.hpp"

namespace ver::hydro {

namespace {

SolidRow read_row(std::string_view file, int line, const std::string& name,
                  const std::string& vp_file) {
  register_host_messages();
  take_host_messages();
  std::array<double, VER_NUI> ui{};
  std::string row = name;
  for (char& ch : row) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  int ierr = 0;
  uinep_(vp_file.data(), row.data(), ui.data(), &ierr, vp_file.size(), row.size());
  if (ierr != VER_OK) {
    const std::string text = joined(take_host_messages(), MessageKind::kFatal);
    deck_fail(file, line, "palpha",
              fmt::format("the solid's VP_data row '{}' cannot be read from '{}' (UINEP IERR = "
                          "{}){}{}",
                          row, vp_file, ierr, text.empty() ? "" : ": ", text));
  }
  take_host_messages();
  SolidRow r;
  r.rho0 = ui[VER_UI_RHO - 1];
  r.rhos = ui[VER_UI_RHOS - 1];
  r.c0s = ui[VER_UI_C0S - 1];
  r.b0s = ui[VER_UI_B0S - 1];
  r.alf = ui[VER_UI_ALF - 1];
  r.bet = ui[VER_UI_BET - 1];
  r.gams = ui[VER_UI_GAMS - 1];
  r.cvs = ui[VER_UI_CVS - 1];
  r.prs0 = ui[VER_UI_PRS0 - 1];
  r.y1c = ui[VER_UI_Y1C - 1];
  for (const auto& [key, v] :
       {std::pair{"RHOS", r.rhos}, std::pair{"C0S", r.c0s}, std::pair{"ALF", r.alf},
        std::pair{"GAMS", r.gams}, std::pair{"CVS", r.cvs}})
    if (!(v > 0.0 && std::isfinite(v)))
      deck_fail(file, line, "palpha",
                fmt::format("row '{}': {} = {} must be positive for the solid EOS", row, key, v));
  return r;
}

}  // namespace

PAlphaMaterial make_p_alpha(std::string_view file, int line, const std::string& name,
                            const PAlphaParams& params, const VonMisesParams* vm,
                            const std::string& vp_file) {
  const SolidRow row = read_row(file, line, name, vp_file);
  PAlphaParams k = params;
  if (k.r0 == 0.0) k.r0 = row.rho0;
  PAlphaMaterial m;
  const PAlphaSolid solid(row);
  try {
    m.model = PAlpha(k, solid);
  } catch (const std::invalid_argument& err) {
    deck_fail(file, line, "palpha", err.what());
  }
  if (vm != nullptr) {
    const double g0 = vm->g0 > 0.0 ? vm->g0 : solid.shear0();
    const double y0 = vm->y0 >= 0.0 ? vm->y0 : row.y1c * kDynPerGPa;
    m.strength = PAlphaStrength(g0, y0);
  }
  return m;
}

}  // namespace ver::hydro
