// The solid under the P-alpha comparator: the solid phase of the VER model (report eq. 11, the
// potential of eos_module/phases.hpp) with the constants of a VP_data row, in host units (the
// potential is unit-agnostic: a0, b0 in cm/s, cv in erg/(g eV), T0 in eV, p0 in dyn/cm2). The
// strain term is zero: the comparator's deviator is the host's von Mises update.
//
// Energy form without a solve: at fixed density e is linear in the thermal energy, so with the
// reference isentrope S = 0 (e_r(rho), p_r(rho), T_r(rho) = T0 delta^gamma0)
//   p_s = p_r + gamma0 rho (e - e_r),   T_s = T_r + (e - e_r) / cv   (Grueneisen gamma0).
// p_alpha_solid.cpp is the one file of the host that includes library headers other than
// abi/ver_abi.h (the eos_module solid phase): the comparator shares the VER model's solid,
// nothing else (tests/test_hydro_isolation.cpp allows exactly that file and those headers).
// This header keeps the constants in its own struct, so no library header reaches the rest of
// the host through it.
#pragma once

namespace ver::hydro {

/// The solid at (rho_s, e): pressure, (dp/drho)_e, (dp/de)_rho, the (frozen) sound speed
/// squared and the temperature; host units.
struct SolidPoint {
  double p = 0.0;
  double dpdr = 0.0;  // (dp_s/drho_s)_e
  double dpde = 0.0;  // (dp_s/de)_rho = gamma0 rho_s
  double cs2 = 0.0;   // (dp_s/drho_s)_S
  double T = 0.0;     // eV (may be <= 0 below the cold curve: the caller checks)
};

/// The VP_data row's solid in model units (UI order, ver_abi.h), converted to host units.
struct SolidRow {
  double rhos = 0.0, c0s = 0.0, b0s = 0.0, alf = 0.0, bet = 0.0, gams = 0.0, cvs = 0.0,
         prs0 = 0.0;  // model units: g/cm3, km/s, (km/s)^2/K, GPa
  double rho0 = 0.0;  // the row's porous density RHO, g/cm3
  double y1c = 0.0;   // the row's low-rate compressive yield, GPa
};

/// The constants of eq. 11 in host units (the fields of eos::SolidConstants, same order).
struct SolidHostConstants {
  double rho0 = 0.0, a0 = 0.0, b0 = 0.0, alpha = 0.0, beta = 0.0, gamma = 0.0, cv = 0.0, T0 = 0.0,
         p0 = 0.0;
};

class PAlphaSolid {
 public:
  PAlphaSolid() = default;
  explicit PAlphaSolid(const SolidRow& row);

  SolidPoint at(double rho_s, double e) const;
  /// Specific energy at (rho_s, T) (T in eV).
  double energy_at(double rho_s, double T) const;
  double rho0() const { return k_.rho0; }    // rho0s
  double shear0() const { return shear0_; }  // rho0s b0^2, dyn/cm2
  double t0() const { return k_.T0; }        // eV
  double p0() const { return k_.p0; }        // dyn/cm2
  double gamma() const { return k_.gamma; }
  double cv() const { return k_.cv; }

 private:
  SolidHostConstants k_;
  double shear0_ = 0.0;
};

}  // namespace ver::hydro
