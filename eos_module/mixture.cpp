#include "eos_module/mixture.hpp"

#include <cmath>

#include "eos_module/entropy_solve.hpp"
#include "eos_module/phases.hpp"

namespace ver::eos {
namespace {

bool finite_deviator(const Deviator5& d) {
  for (double x : d)
    if (!std::isfinite(x)) return false;
  return true;
}

bool all_finite(const Thermo& t) {
  return std::isfinite(t.p) && std::isfinite(t.T) && std::isfinite(t.cs2) &&
         std::isfinite(t.dp_drho_T) && std::isfinite(t.dp_dT_rho) && std::isfinite(t.de_drho_T) &&
         std::isfinite(t.de_dT_rho);
}

EosStatus check(double rho, double x, const MixtureIsv& isv) {
  if (!(std::isfinite(rho) && rho > 0.0 && std::isfinite(x) && std::isfinite(isv.chi) &&
        finite_deviator(isv.e) && finite_deviator(isv.lambda)))
    return EosStatus::kBadInput;
  if (!(isv.c > 0.0 && isv.c < 1.0 && isv.theta > 0.0 && isv.theta < 1.0))
    return EosStatus::kFractionOutOfRange;
  return EosStatus::kOk;
}

/// Exponents of the thermal terms: phase k contributes exp(l_k + k_k S) (see entropy_solve.hpp).
struct ThermalTerms {
  double l1, k1, l2, k2;
};

/// Terms of the temperatures: T1 = exp(l1 + k1 S), T2 = exp(l2 + k2 S).
ThermalTerms temperature_terms(const MixtureConstants& k, const PhaseSplit& ph,
                               const MixtureIsv& isv) {
  const double c = isv.c;
  const double m2 = 1.0 - c;
  ThermalTerms t;
  t.k1 = 1.0 / (2.0 * c * k.gas.cv);
  t.k2 = 1.0 / (2.0 * m2 * k.solid.cv);
  t.l1 = std::log(k.gas.T0) + (k.gas.gamma - 1.0) * std::log(ph.rho1 / k.gas.rho0) + isv.chi * t.k1;
  t.l2 = std::log(k.solid.T0) + k.solid.gamma * std::log(ph.rho2 / k.solid.rho0) - isv.chi * t.k2;
  return t;
}

}  // namespace

PhaseSplit split(double rho, double S, const MixtureIsv& isv) {
  const double c = isv.c, th = isv.theta;
  PhaseSplit ph;
  ph.rho1 = rho * c / th;
  ph.rho2 = rho * (1.0 - c) / (1.0 - th);
  ph.S1 = 0.5 * (S + isv.chi) / c;
  ph.S2 = 0.5 * (S - isv.chi) / (1.0 - c);
  for (int i = 0; i < 5; ++i)
    ph.e2[i] = (1.0 - th) * (isv.e[i] - isv.lambda[i] * th) / (1.0 - c);  // eq. 6
  ph.q2 = contract(ph.e2, ph.e2);
  return ph;
}

namespace {

Potential combine(const Potential& g, const Potential& s, double c, double r1, double r2) {
  const double m2 = 1.0 - c;
  Potential f;  // eq. 7 at fixed c, theta, chi, e_ij, lambda_ij
  f.e = c * g.e + m2 * s.e;
  f.e_r = c * r1 * g.e_r + m2 * r2 * s.e_r;
  f.e_rr = c * r1 * r1 * g.e_rr + m2 * r2 * r2 * s.e_rr;
  f.e_S = 0.5 * (g.e_S + s.e_S);
  f.e_SS = 0.25 * (g.e_SS / c + s.e_SS / m2);
  f.e_rS = 0.5 * (r1 * g.e_rS + r2 * s.e_rS);
  return f;
}

}  // namespace

Potential mixture_potential(const MixtureConstants& k, double rho, double S,
                            const MixtureIsv& isv) {
  const PhaseSplit ph = split(rho, S, isv);
  return combine(gas_potential(k.gas, ph.rho1, ph.S1),
                 solid_potential(k.solid, ph.rho2, ph.S2, ph.q2), isv.c, ph.rho1 / rho,
                 ph.rho2 / rho);
}

MixturePoint evaluate(const MixtureConstants& k, double rho, double S, const MixtureIsv& isv) {
  MixturePoint out;
  out.rho = rho;
  out.S = S;
  out.status = check(rho, S, isv);
  if (out.status != EosStatus::kOk) return out;
  out.phases = split(rho, S, isv);
  const PhaseSplit& ph = out.phases;
  const Potential g = gas_potential(k.gas, ph.rho1, ph.S1);
  const Potential s = solid_potential(k.solid, ph.rho2, ph.S2, ph.q2);
  const Potential f = combine(g, s, isv.c, ph.rho1 / rho, ph.rho2 / rho);
  out.e = f.e;
  out.mix = thermo_from(f, rho);
  out.gas = thermo_from(g, ph.rho1);
  out.solid = thermo_from(s, ph.rho2);
  out.G2 = solid_shear_modulus(k.solid, ph.rho2);
  for (int i = 0; i < 5; ++i) out.s2[i] = 2.0 * out.G2 * ph.rho2 * ph.e2[i];  // eq. 13
  const double s2_rho_e2 = 2.0 * out.G2 * ph.rho2 * ph.rho2 * ph.q2;
  out.Pi0 = (out.solid.p - out.gas.p - s2_rho_e2) / rho;  // eq. 8
  out.Psi = 0.5 * (out.gas.T - out.solid.T);
  if (!(out.gas.T > 0.0 && out.solid.T > 0.0 && all_finite(out.mix) && all_finite(out.gas) &&
        all_finite(out.solid))) {
    out.status = EosStatus::kOutOfRange;
  } else if (!(out.mix.cs2 > 0.0)) {
    out.status = EosStatus::kImaginarySoundSpeed;
  } else {
    out.cs = std::sqrt(out.mix.cs2);
  }
  return out;
}

double cold_energy(const MixtureConstants& k, const PhaseSplit& ph, double c) {
  const SolidConstants& s = k.solid;
  const double cold_gas = -k.gas.cv * k.gas.T0;
  const double cold_solid = solid_potential(s, ph.rho2, 0.0, ph.q2).e -
                            s.cv * s.T0 * std::exp(s.gamma * std::log(ph.rho2 / s.rho0));
  return c * cold_gas + (1.0 - c) * cold_solid;
}

Forces forces(const MixtureConstants& k, double rho, double S, const MixtureIsv& isv) {
  Forces f;
  f.status = check(rho, S, isv);
  if (f.status != EosStatus::kOk) return f;
  const PhaseSplit ph = split(rho, S, isv);
  const GasConstants& g = k.gas;
  const SolidConstants& s = k.solid;
  f.T1 = gas_temperature(g, ph.rho1, ph.S1);
  f.p1 = (g.gamma - 1.0) * g.cv * ph.rho1 * f.T1;  // eq. 14
  const double ld = std::log(ph.rho2 / s.rho0);
  const double da = std::exp(s.alpha * ld), dam1 = std::expm1(s.alpha * ld);
  const double db = std::exp(s.beta * ld), dg = std::exp(s.gamma * ld);
  const double r2 = ph.rho2 * ph.rho2;
  const double C_r = s.a0 * s.a0 / (s.alpha * ph.rho2) * dam1 * da;
  const double W = s.b0 * s.b0 * r2 * db * ph.q2;
  const double Th = s.cv * s.T0 * dg * std::expm1(ph.S2 / s.cv);
  f.T2 = s.T0 * dg * std::exp(ph.S2 / s.cv);
  f.dp2_dT2 = s.gamma * ph.rho2 * s.cv;
  f.p2 = r2 * C_r + (s.beta + 2.0) * W * ph.rho2 + s.gamma * ph.rho2 * Th + s.p0;  // eq. 11, 13
  f.work = 2.0 * W * ph.rho2;  // 2 G2 rho2^2 q2 with G2 = rho2 b0^2 delta^beta
  // d(p2 - work)/drho2 at fixed S2 and rho2^2 q2: rho2^2 C_r is the cold pressure, beta W rho2
  // goes as rho2^(beta+1), gamma rho2 cv (T2 - T0 delta^gamma) as rho2^(gamma+1).
  const double C_rr =
      s.a0 * s.a0 / (s.alpha * r2) * ((2.0 * s.alpha - 1.0) * da * da - (s.alpha - 1.0) * da);
  const double cold_stiffness = 2.0 * ph.rho2 * C_r + r2 * C_rr + s.beta * (s.beta + 1.0) * W -
                                s.gamma * (s.gamma + 1.0) * s.cv * s.T0 * dg;
  f.dPi0_dtheta_cold = cold_stiffness * ph.rho2 / (1.0 - isv.theta);
  f.Pi0 = (f.p2 - f.p1 - f.work) / rho;
  f.Psi = 0.5 * (f.T1 - f.T2);
  if (!(f.T1 > 0.0 && f.T2 > 0.0 && std::isfinite(f.p1) && std::isfinite(f.p2) &&
        std::isfinite(f.work)))
    f.status = EosStatus::kOutOfRange;
  return f;
}

Forces shift_chi(const MixtureConstants& k, const Forces& f, double rho, double c, double dchi) {
  Forces out = f;
  out.T1 = f.T1 * std::exp(0.5 * dchi / (c * k.gas.cv));
  out.T2 = f.T2 * std::exp(-0.5 * dchi / ((1.0 - c) * k.solid.cv));
  out.p1 = f.p1 * (out.T1 / f.T1);
  out.p2 = f.p2 + f.dp2_dT2 * (out.T2 - f.T2);
  out.Pi0 = (out.p2 - out.p1 - out.work) / rho;
  out.Psi = 0.5 * (out.T1 - out.T2);
  if (!(out.T1 > 0.0 && out.T2 > 0.0 && std::isfinite(out.p1) && std::isfinite(out.p2)))
    out.status = EosStatus::kOutOfRange;
  return out;
}

MixturePoint energy_form(const MixtureConstants& k, double rho, double e, const MixtureIsv& isv,
                         const SolverOptions& options) {
  MixturePoint out;
  out.rho = rho;
  out.e = e;
  out.status = check(rho, e, isv);
  if (out.status != EosStatus::kOk) return out;
  const double c = isv.c;
  const PhaseSplit ph = split(rho, 0.0, isv);
  const ThermalTerms t = temperature_terms(k, ph, isv);
  // Energy: e = cold + c cvg T1 + (1-c) cvs T2; the thermal terms are exp(l + ln(m cv) + k S).
  const double B = e - cold_energy(k, ph, c);
  if (!(B > 0.0)) {
    out.status = EosStatus::kBelowColdCurve;
    return out;
  }
  const EntropySolve r = solve_log_sum_exp(t.l1 + std::log(c * k.gas.cv), t.k1,
                                           t.l2 + std::log((1.0 - c) * k.solid.cv), t.k2,
                                           std::log(B), options.tolerance, options.max_iterations);
  out = evaluate(k, rho, r.x, isv);
  out.iterations = r.iterations;
  if (!r.converged) out.status = EosStatus::kNoConvergence;
  return out;
}

MixturePoint temperature_form(const MixtureConstants& k, double rho, double T,
                              const MixtureIsv& isv, const SolverOptions& options) {
  MixturePoint out;
  out.rho = rho;
  out.status = check(rho, T, isv);
  if (out.status == EosStatus::kOk && !(T > 0.0)) out.status = EosStatus::kBadInput;
  if (out.status != EosStatus::kOk) return out;
  const PhaseSplit ph = split(rho, 0.0, isv);
  const ThermalTerms t = temperature_terms(k, ph, isv);
  const EntropySolve r = solve_log_sum_exp(t.l1, t.k1, t.l2, t.k2, std::log(2.0 * T),
                                           options.tolerance, options.max_iterations);
  out = evaluate(k, rho, r.x, isv);
  out.iterations = r.iterations;
  if (!r.converged) out.status = EosStatus::kNoConvergence;
  return out;
}

}  // namespace ver::eos
