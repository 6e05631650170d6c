// The UI, GC, DC and EC arrays of the ABI (layouts by named index in ver_abi.h): filling
// them from a checked material, and rebuilding the core's model-unit constants from them on
// every physics call. The rebuild copies a few dozen numbers, checks the layout tags, the
// checksum and the controls, and never allocates: the library caches nothing.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "abi/ver_abi.h"
#include "ep_module/material.hpp"
#include "ep_module/model_levels.hpp"
#include "ep_module/vp_options.hpp"

namespace ver::abi {

/// 0-based offset of a 1-based named index of ver_abi.h.
constexpr std::size_t at(int one_based) {
  return static_cast<std::size_t>(one_based - 1);
}

using GcArray = std::array<double, VER_NGC>;
using DcArray = std::array<double, VER_NDC>;
using EcArray = std::array<double, VER_NEC>;

GcArray make_gc(const Material& m);
/// `ui` is the host's full UI (VER_NUI values, checksummed); `cs_init` is the frozen sound
/// speed at the initial state, model units (km/s).
DcArray make_dc(const Material& m, const double* ui, double cs_init);
/// EC from the deck values (densities, g/cm3).
EcArray make_ec(double r0, double t0, double cv);

/// Checksum of UI and DC's private section (an integer below 2^48, exact in a double).
double checksum(const double* ui, const double* dc);

/// The optional keys (UI(28:33)) as numbers, and back; the errors of `ui_to_options` name
/// each key, its value and the allowed values (empty when all are valid; no allocation then).
void options_to_ui(const MaterialOptions& options, double* ui);
std::vector<std::string> ui_to_options(const double* ui, MaterialOptions& options);

/// What is wrong with the arrays handed to a physics call (for the message).
struct LayoutProblem {
  const char* array = "";  // "GC", "DC", "EC", "UI"
  int slot = 0;            // 1-based index of the offending value (0: the array as a whole)
  double value = 0.0;
  const char* what = "";
};

/// The constants of one material as the physics calls need them, in model units.
struct Rebuilt {
  Material material;
  ModelLevels levels;
};

/// Rebuilds the material from UI, GC, DC; false (and `problem` set) when they were not
/// filled by UINCHK or were changed since.
bool rebuild(const double* ui, const double* gc, const double* dc, Rebuilt& out,
             LayoutProblem& problem);

/// Checks EC's tag (filled by EOSVEI).
bool ec_filled(const double* ec, LayoutProblem& problem);

}  // namespace ver::abi
