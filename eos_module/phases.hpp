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

/// e^x from em1 = expm1(x) without a second exponential where 1 + em1 keeps full precision
/// (e^x >= 1/2); below, where 1 + em1 would lose the digits of a small e^x, exp(x) itself.
inline double exp_from_expm1(double x, double em1) {
  return em1 > -0.5 ? 1.0 + em1 : std::exp(x);
}

/// The gas potential from x = (g-1) ln(rho/rho0) + S/cv: T = T0 e^x, e = cv T0 (e^x - 1).
inline Potential gas_potential_from(const GasConstants& g, double rho, double x) {
  const double em1 = std::expm1(x);
  const double T = g.T0 * exp_from_expm1(x, em1);
  const double gm1 = g.gamma - 1.0;
  Potential f;
  f.e = g.cv * g.T0 * em1;
  f.e_r = gm1 * g.cv * T / rho;
  f.e_S = T;
  f.e_rr = gm1 * (gm1 - 1.0) * g.cv * T / (rho * rho);
  f.e_rS = gm1 * T / rho;
  f.e_SS = T / g.cv;
  return f;
}

inline Potential gas_potential(const GasConstants& g, double rho, double S) {
  return gas_potential_from(g, rho, (g.gamma - 1.0) * std::log(rho / g.rho0) + S / g.cv);
}

/// Entropy of the gas at density rho and temperature T.
inline double gas_entropy(const GasConstants& g, double rho, double T) {
  return g.cv * (std::log(T / g.T0) - (g.gamma - 1.0) * std::log(rho / g.rho0));
}

/// The powers of the solid's compression delta = rho/rho0 in eq. 11 and 13, each exponential
/// evaluated once: delta^alpha - 1 by expm1 (the cold term near the reference), delta^alpha from
/// it, delta^beta (delta itself when beta = 1, as for the report's sand) and delta^gamma.
struct SolidPowers {
  double ld = 0.0;    // ln delta
  double dam1 = 0.0;  // delta^alpha - 1
  double da = 0.0;    // delta^alpha
  double db = 0.0;    // delta^beta
  double dg = 0.0;    // delta^gamma
};

inline SolidPowers solid_powers(const SolidConstants& s, double rho) {
  SolidPowers p;
  const double delta = rho / s.rho0;
  p.ld = std::log(delta);
  p.dam1 = std::expm1(s.alpha * p.ld);
  p.da = 1.0 + p.dam1;
  p.db = s.beta == 1.0 ? delta : std::exp(s.beta * p.ld);
  p.dg = std::exp(s.gamma * p.ld);
  return p;
}

/// Shear modulus of the solid, eq. 13: G2 = rho2 b0^2 delta^beta0.
inline double solid_shear_modulus(const SolidConstants& s, double rho, const SolidPowers& p) {
  return rho * s.b0 * s.b0 * p.db;
}

inline double solid_shear_modulus(const SolidConstants& s, double rho) {
  return rho * s.b0 * s.b0 * std::exp(s.beta * std::log(rho / s.rho0));
}

/// Solid, eq. 11 with eq. 13: q = e2_ij e2_ij is the squared specific strain deviator of the
/// solid, so the shear energy is G2/rho2 (rho2 e2_ij)(rho2 e2_ij) = b0^2 delta^beta rho2^2 q.
/// `sS` is S/cv.
inline Potential solid_potential_from(const SolidConstants& s, double rho, const SolidPowers& p,
                                      double sS, double q) {
  const double em1S = std::expm1(sS);
  const double da = p.da, dam1 = p.dam1;
  const double a2 = s.a0 * s.a0;
  const double r2 = rho * rho;
  // cold compression a0^2/(2 alpha^2) (delta^alpha - 1)^2
  const double C = a2 / (2.0 * s.alpha * s.alpha) * dam1 * dam1;
  const double C_r = a2 / (s.alpha * rho) * dam1 * da;
  const double C_rr =
      a2 / (s.alpha * r2) * ((2.0 * s.alpha - 1.0) * da * da - (s.alpha - 1.0) * da);
  // shear energy b0^2 rho^2 delta^beta q
  const double W = s.b0 * s.b0 * r2 * p.db * q;
  const double W_r = (s.beta + 2.0) * W / rho;
  const double W_rr = (s.beta + 2.0) * (s.beta + 1.0) * W / r2;
  // thermal cv T0 delta^gamma (exp(S/cv) - 1)
  const double T = s.T0 * p.dg * exp_from_expm1(sS, em1S);
  const double Th = s.cv * s.T0 * p.dg * em1S;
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

inline Potential solid_potential(const SolidConstants& s, double rho, double S, double q) {
  return solid_potential_from(s, rho, solid_powers(s, rho), S / s.cv, q);
}

/// Entropy of the solid at density rho and temperature T.
inline double solid_entropy(const SolidConstants& s, double rho, double T) {
  return s.cv * (std::log(T / s.T0) - s.gamma * std::log(rho / s.rho0));
}

}  // namespace ver::eos
