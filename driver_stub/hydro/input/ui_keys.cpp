#include "driver_stub/hydro/input/ui_keys.hpp"

#include <array>
#include <cctype>
#include <utility>

#include "abi/ver_abi.h"

namespace ver::hydro {

namespace {

constexpr std::array<std::pair<std::string_view, int>, VER_NUI> kKeys{{
    {"RHO", VER_UI_RHO},           {"C0G", VER_UI_C0G},     {"GAMG", VER_UI_GAMG},
    {"RHOS", VER_UI_RHOS},         {"C0S", VER_UI_C0S},     {"B0S", VER_UI_B0S},
    {"ALF", VER_UI_ALF},           {"BET", VER_UI_BET},     {"GAMS", VER_UI_GAMS},
    {"CVS", VER_UI_CVS},           {"PRS0", VER_UI_PRS0},   {"LGEP1", VER_UI_LGEP1},
    {"LGEP2", VER_UI_LGEP2},       {"Y1C", VER_UI_Y1C},     {"Y2C", VER_UI_Y2C},
    {"Y1T", VER_UI_Y1T},           {"Y2T", VER_UI_Y2T},     {"AN2", VER_UI_AN2},
    {"AM2", VER_UI_AM2},           {"TET00", VER_UI_TET00}, {"PCR", VER_UI_PCR},
    {"ANCR", VER_UI_ANCR},         {"PSI00", VER_UI_PSI00}, {"D0", VER_UI_D0},
    {"AKG", VER_UI_AKG},           {"AKS", VER_UI_AKS},     {"AHTS", VER_UI_AHTS},
    {"STRENGTH", VER_UI_STRENGTH}, {"HEATX", VER_UI_HEATX}, {"COMPACT", VER_UI_COMPACT},
    {"YFIT", VER_UI_YFIT},         {"NTOL", VER_UI_NTOL},   {"NMAXIT", VER_UI_NMAXIT},
    {"FRAME", VER_UI_FRAME},
}};

bool same(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
        std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

std::optional<int> ui_index(std::string_view name) {
  for (const auto& [key, index] : kKeys)
    if (same(key, name)) return index;
  return std::nullopt;
}

std::string_view ui_key_list() {
  return "RHO, C0G, GAMG, RHOS, C0S, B0S, ALF, BET, GAMS, CVS, PRS0, LGEP1, LGEP2, Y1C, Y2C, "
         "Y1T, Y2T, AN2, AM2, TET00, PCR, ANCR, PSI00, D0, AKG, AKS, AHTS, STRENGTH, HEATX, "
         "COMPACT, YFIT, NTOL, NMAXIT, FRAME";
}

}  // namespace ver::hydro
