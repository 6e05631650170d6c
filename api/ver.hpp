// The C++ API of the VER library (docs/api.md): what a C++ host or a calibration script needs,
// without the library's internal headers. A Material is read from a VP_data file; it gives its
// parameters, the two forms of its mixture EOS (report eq. 6-8), the constitutive update of one
// cell (report eq. 2-5, 9, 15-23) and its shock Hugoniots. Model units throughout (cm, g,
// 10 us, K: pressure in GPa, specific energy in (km/s)^2, velocity in km/s); stress positive
// in tension. A Fortran or C host uses abi/ver_abi.h instead. Nothing here throws except
// std::bad_alloc; failures are reported in the results.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "isv/state.hpp"  // eos::MixtureIsv, CeIsv (generated from isv/table.hpp)

namespace ver::api {

/// A mixture EOS state and its derivatives at fixed extra variables.
struct EosState {
  bool ok = false;
  std::string status;  // "ok" or what failed
  int code = 0;        // the same as a number: 0 ok (docs/eos.md lists the EOS statuses)
  int iterations = 0;  // Newton iterations of the entropy solve
  double rho = 0.0;    // g/cm3
  double e = 0.0;      // specific internal energy, (km/s)^2, 0 at the reference state
  double S = 0.0;      // specific entropy, (km/s)^2/K
  double p = 0.0;      // pressure, GPa
  double T = 0.0;      // temperature (T1 + T2)/2, K
  double cs = 0.0;     // frozen sound speed, km/s (0 when imaginary)
  double dp_drho_T = 0.0, dp_dT_rho = 0.0, de_drho_T = 0.0, de_dT_rho = 0.0;
  double p_gas = 0.0, T_gas = 0.0;        // phase 1
  double p_solid = 0.0, T_solid = 0.0;    // phase 2 (shear energy included)
  double rho_gas = 0.0, rho_solid = 0.0;  // phase densities, g/cm3
};

/// Symmetric tensor, order 11, 22, 33, 12, 23, 31.
using Sym6 = std::array<double, 6>;

struct CellInput {
  Sym6 D{};              // half-step symmetric velocity gradient, 1/(10 us)
  double dt = 0.0;       // 10 us
  double rho_new = 0.0;  // density at n+1, g/cm3
  double p_old = 0.0;    // mixture pressure at n, GPa
};

struct CellResult {
  bool ok = false;
  std::string status;               // "ok" or what failed (the extra variables are unchanged)
  int code = 0;                     // the same as a number: 0 ok (docs/update.md)
  Sym6 s{};                         // stress deviator at n+1, GPa
  double usm = 0.0;                 // uniaxial-strain modulus rho c_L^2 at n+1, GPa
  double entropy_production = 0.0;  // dS of eq. 20 over the step, (km/s)^2/K
  int compaction_iterations = 0, heat_iterations = 0, strength_iterations = 0;
};

enum class HugoniotKind { kMixture, kSolid };  // porous mixture in p-T equilibrium; solid alone

struct HugoniotPoint {
  bool ok = false;
  double p = 0.0, rho = 0.0, Us = 0.0, up = 0.0, T = 0.0, e = 0.0;
  double theta = 0.0;      // gas volume fraction behind the shock (0 for kSolid)
  double rho_solid = 0.0;  // solid phase density behind the shock, g/cm3
  int code = 0;            // EOS status of the point as a number, 0 ok
};

class Material {
 public:
  /// Reads `vp_data` (the whole file is checked) and builds material `name`
  /// (case-insensitive). nullopt and `error` (file, line, key) when it cannot.
  static std::optional<Material> load(const std::filesystem::path& vp_data, std::string_view name,
                                      std::string* error = nullptr);
  /// The same with `values` replacing keys of the row ({"PSI00", 300.0}: a calibration's trial
  /// values) before the row is checked and its derived constants built; an unknown key is an
  /// error.
  static std::optional<Material> load(const std::filesystem::path& vp_data, std::string_view name,
                                      const std::vector<std::pair<std::string, double>>& values,
                                      std::string* error = nullptr);

  const std::string& name() const;
  /// The value of a VP_data key ("RHO", ..., "AHTS", or an optional key "HEATX", ...) as read
  /// (model input units), nullopt for an unknown key.
  std::optional<double> parameter(std::string_view key) const;
  /// The names of every key, in UI order.
  static std::vector<std::string> parameter_names();

  /// The reference state: both phases at their reference densities, S = chi = 0.
  CeIsv initial_state() const;

  /// EOS, energy form (rho, e) and temperature form (rho, T), at fixed extra variables.
  EosState energy_form(double rho, double e, const eos::MixtureIsv& isv) const;
  EosState temperature_form(double rho, double T, const eos::MixtureIsv& isv) const;

  /// The Lagrangian update of one cell: `isv` at n on entry, at n+1 on return (rho_old, S_old
  /// are left for the caller's post-EOS store); unchanged when the update fails.
  CellResult update(const CellInput& in, CeIsv& isv) const;

  /// n points log-spaced in [p_min, p_max] GPa (n = 1: p_min alone), from the material's
  /// initial state.
  std::vector<HugoniotPoint> hugoniot(HugoniotKind kind, double p_min, double p_max, int n) const;

 private:
  struct Impl;
  explicit Material(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace ver::api
