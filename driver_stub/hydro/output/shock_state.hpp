// The behind-shock state of a target material (the sand) from a run's profiles: pressure,
// density, particle velocity and shock velocity, each with an uncertainty, and the
// Rankine-Hugoniot jump conditions checked against them (docs/performance.md, section 1).
// The shock runs in +x into the target at rest; the layer is the target between its left end
// (the interface with the driver) and the front.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ver::hydro {

/// One profile of one material: cell centres and the values of the profile CSV, host units.
struct MaterialProfile {
  double t = 0.0;              // s
  std::vector<double> x;       // cell centres, cm
  std::vector<double> vf;      // the material's volume fraction
  std::vector<double> rho, p;  // the material's density g/cm3 and pressure dyn/cm2
  std::vector<double> sxx;     // its axial stress deviator (tension positive; empty: 0)
  std::vector<double> u;       // the cell's velocity, cm/s
};

/// The shocked layer in one profile.
struct ShockedLayer {
  bool found = false;
  std::string reason;                  // why not found
  double x_interface = 0.0;            // the target's left end, cm
  double x_front = 0.0;                // where pxx falls through (max + ahead) / 2, cm
  double front_width = 0.0;            // between the 90 % and 10 % crossings, cm
  double cell = 0.0;                   // the cell size at the front, cm
  double mass = 0.0;                   // target mass in the layer, g/cm2
  double rho_mean = 0.0;               // mass / thickness
  double rho_peak = 0.0;               // largest density of the core cells
  double rho_ahead = 0.0;              // the target's density ahead of the front (median)
  double p = 0.0, p_spread = 0.0;      // pressure: median, half the interquartile range (core)
  double pxx = 0.0, pxx_spread = 0.0;  // the normal stress p - s_xx, the same
  double up = 0.0, up_spread = 0.0;    // the same for the cell velocity
  int core_cells = 0;
  double thickness() const { return x_front - x_interface; }
};

/// A value and its uncertainty (one standard-error-like half width, see the doc).
struct Uncertain {
  double value = 0.0;
  double err = 0.0;
};

struct ShockState {
  bool ok = false;
  std::string reason;
  double t = 0.0;                 // the profile the state is taken from (the last with a layer)
  int profiles = 0;               // profiles with a layer used for the shock velocity
  ShockedLayer layer;             // at t
  double rho0 = 0.0;              // ahead of the front
  Uncertain p, pxx, rho, up, us;  // host units (dyn/cm2, g/cm3, cm/s, cm/s)
  Uncertain rho_rh, pxx_rh;       // rho0 Us / (Us - up) and rho0 Us up from the measured Us, up
};

/// The shocked layer of one profile, found on the normal stress pxx = p - s_xx (the quantity of
/// the momentum jump; with strength it differs from p). p_floor: a layer whose peak pxx exceeds
/// the pxx ahead by less than this is "not shocked" (dyn/cm2).
ShockedLayer shocked_layer(const MaterialProfile& m, double p_floor = 1e7);

/// The state from time-ordered profiles: the layer of the last profile (not ok if it has none,
/// so that runs are compared at the same time), and Us from the front positions of the last
/// three (or two) profiles with a layer.
ShockState shock_state(const std::vector<MaterialProfile>& profiles, double p_floor = 1e7);

/// Reads every profile_NNNN.csv of a run directory for `material` (empty: the VER material,
/// the one with a TET_ column). Throws std::runtime_error naming the file.
std::vector<MaterialProfile> read_profiles(const std::filesystem::path& run_dir,
                                           std::string& material);

}  // namespace ver::hydro
