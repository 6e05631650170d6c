// The two phase potentials as functions of their own density, entropy and strain.
// Powers and exponentials are evaluated in logarithmic form; differences near the reference
// state use expm1 so that p = p0, T = T0 hold to round-off there.
#pragma once

#include <cmath>

#include "eos_module/constants.hpp"
#include "eos_module/potential.hpp"

namespace ver::eos {

/// Gas, eq. 14 (corrected): T1 = T0 delta^(g-1) exp(S1/cv), e1 = cv (T1 - T0).
inline double gas_temperature(const GasConstants& g, double rho, double S) {
  return g.T0 * std::exp((g.gamma - 1.0) * std::log(rho / g.rho0) + S / g.cv);
}

inline Potential gas_potential(const GasConstants& g, double rho, double S) {
  const double x = (g.gamma - 1.0) * std::log(rho / g.rho0) + S / g.cv;
  const double T = g.T0 * std::exp(x);
  const double gm1 = g.gamma - 1.0;
  Potential f;
  f.e = g.cv * g.T0 * std::expm1(x);
  f.e_r = gm1 * g.cv * T / rho;
  f.e_S = T;
  f.e_rr = gm1 * (gm1 - 1.0) * g.cv * T / (rho * rho);
  f.e_rS = gm1 * T / rho;
  f.e_SS = T / g.cv;
  return f;
}

/// Entropy of the gas at density rho and temperature T.
inline double gas_entropy(const GasConstants& g, double rho, double T) {
  return g.cv * (std::log(T / g.T0) - (g.gamma - 1.0) * std::log(rho / g.rho0));
}

/// Shear modulus of the solid, eq. 13: G2 = rho2 b0^2 delta^beta0.
inline double solid_shear_modulus(const SolidConstants& s, double rho) {
  return rho * s.b0 * s.b0 * std::exp(s.beta * std::log(rho / s.rho0));
}

/// Solid, eq. 11 with eq. 13: q = e2_ij e2_ij is the squared specific strain deviator of the
/// solid, so the shear energy is G2/rho2 (rho2 e2_ij)(rho2 e2_ij) = b0^2 delta^beta rho2^2 q.
inline Potential solid_potential(const SolidConstants& s, double rho, double S, double q) {
  const double ld = std::log(rho / s.rho0);
  const double da = std::exp(s.alpha * ld);  // delta^alpha
  const double dam1 = std::expm1(s.alpha * ld);
  const double a2 = s.a0 * s.a0;
  const double r2 = rho * rho;
  // cold compression a0^2/(2 alpha^2) (delta^alpha - 1)^2
  const double C = a2 / (2.0 * s.alpha * s.alpha) * dam1 * dam1;
  const double C_r = a2 / (s.alpha * rho) * dam1 * da;
  const double C_rr =
      a2 / (s.alpha * r2) * ((2.0 * s.alpha - 1.0) * da * da - (s.alpha - 1.0) * da);
  // shear energy b0^2 rho^2 delta^beta q
  const double W = s.b0 * s.b0 * r2 * std::exp(s.beta * ld) * q;
  const double W_r = (s.beta + 2.0) * W / rho;
  const double W_rr = (s.beta + 2.0) * (s.beta + 1.0) * W / r2;
  // thermal cv T0 delta^gamma (exp(S/cv) - 1)
  const double dg = std::exp(s.gamma * ld);
  const double T = s.T0 * dg * std::exp(S / s.cv);
  const double Th = s.cv * s.T0 * dg * std::expm1(S / s.cv);
  // ambient-pressure shift p0/rho0 - p0/rho
  const double P = s.p0 * (1.0 / s.rho0 - 1.0 / rho);
  Potential f;
  f.e = C + W + Th + P;
  f.e_r = C_r + W_r + s.gamma * Th / rho + s.p0 / r2;
  f.e_S = T;
  f.e_rr = C_rr + W_rr + s.gamma * (s.gamma - 1.0) * Th / r2 - 2.0 * s.p0 / (r2 * rho);
  f.e_rS = s.gamma * T / rho;
  f.e_SS = T / s.cv;
  return f;
}

/// Entropy of the solid at density rho and temperature T.
inline double solid_entropy(const SolidConstants& s, double rho, double T) {
  return s.cv * (std::log(T / s.T0) - s.gamma * std::log(rho / s.rho0));
}

}  // namespace ver::eos
