// Second-order jet of a specific internal energy potential e(rho, S) and the thermodynamic
// quantities that follow from it by the standard identities (docs/model.md section 3).
#pragma once

namespace ver::eos {

/// e and its first and second partial derivatives in density and entropy.
struct Potential {
  double e = 0.0;
  double e_r = 0.0;   // (de/drho)_S = p / rho^2
  double e_S = 0.0;   // (de/dS)_rho = T
  double e_rr = 0.0;  // d2e/drho2
  double e_rS = 0.0;  // d2e/drho dS
  double e_SS = 0.0;  // d2e/dS2
};

/// Everything a host EOS call returns, derived from a potential at density rho.
struct Thermo {
  double p = 0.0;          // rho^2 e_r
  double T = 0.0;          // e_S
  double cs2 = 0.0;        // (dp/drho)_S, square of the (frozen) sound speed
  double dp_drho_T = 0.0;  // (dp/drho)_T
  double dp_dT_rho = 0.0;  // (dp/dT)_rho
  double de_drho_T = 0.0;  // (de/drho)_T
  double de_dT_rho = 0.0;  // (de/dT)_rho = cv
};

inline Thermo thermo_from(const Potential& f, double rho) {
  Thermo t;
  const double r2 = rho * rho;
  t.p = r2 * f.e_r;
  t.T = f.e_S;
  t.cs2 = 2.0 * rho * f.e_r + r2 * f.e_rr;
  const double dp_dS = r2 * f.e_rS;  // (dp/dS)_rho
  const double dT_dS = f.e_SS;       // (dT/dS)_rho
  const double dT_dr = f.e_rS;       // (dT/drho)_S
  t.dp_dT_rho = dp_dS / dT_dS;
  t.dp_drho_T = t.cs2 - dp_dS * dT_dr / dT_dS;
  t.de_dT_rho = f.e_S / dT_dS;
  t.de_drho_T = f.e_r - f.e_S * dT_dr / dT_dS;  // docs/model.md section 3
  return t;
}

}  // namespace ver::eos
