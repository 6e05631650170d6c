#include "eos_module/equilibrium.hpp"

#include <cmath>

#include "common/roots.hpp"
#include "eos_module/phases.hpp"

namespace ver::eos {
namespace {

// Both equilibria are solved in x = ln(rho2 / rho0s), theta = 1 - rho (1-c) / rho2. The cold
// energy of the solid confines the states with T > 0 (or, at given chi, with e above the cold
// limit) to a window of x around x_c, where the solid's zero-temperature pressure vanishes
// (there (de2/drho2)_T = p2(T = 0) / rho2^2 = 0, so the available thermal energy peaks). At the
// window's edges the phases are at T = 0 and the pressure gap is -p2(T = 0): positive on the
// expanded side, negative on the compressed side, a bracket for the balance p1 = p2.

constexpr double kXTolerance = 1e-15;
constexpr double kStep = 0.01;  // first bracket-expansion step in x
constexpr int kExpansions = 80;
constexpr double kXMax = 6.907755278982137;  // ln(1000): rho2 up to 1000 rho0s

/// Zero-temperature pressure of the solid (p is linear in T for eq. 11).
double solid_cold_pressure(const SolidConstants& s, double rho2, double q) {
  const Thermo t = thermo_from(solid_potential(s, rho2, solid_entropy(s, rho2, s.T0), q), rho2);
  return t.p - s.T0 * t.dp_dT_rho;
}

/// Root of f found by expanding from x0 (where f(x0) has sign `from_positive`) in direction dir.
template <class F>
bool expand_to_sign_change(F&& f, double x0, double f0, double dir, double x_limit, double& a,
                           double& fa, double& b, double& fb) {
  a = x0;
  fa = f0;
  double step = kStep;
  for (int i = 0; i < kExpansions; ++i) {
    b = a + dir * step;
    if ((dir > 0.0 && b >= x_limit) || (dir < 0.0 && b <= x_limit)) b = x_limit;
    fb = f(b);
    if (std::isfinite(fb) && (fb > 0.0) != (fa > 0.0)) return true;
    if (b == x_limit) return false;
    a = b;
    fa = fb;
    step *= 1.6;
  }
  return false;
}

/// x where the solid's zero-temperature pressure `cold(x)` vanishes (0 when none is found).
template <class Cold>
double zero_cold_pressure(Cold&& cold, const SolverOptions& o) {
  const double c0 = cold(0.0);
  double a, fa, b, fb;
  if (std::isfinite(c0) && expand_to_sign_change(cold, 0.0, c0, c0 < 0.0 ? 1.0 : -1.0,
                                                 c0 < 0.0 ? std::log(1e3) : -20.0, a, fa, b, fb))
    return brent(cold, a, b, fa, fb, kXTolerance, 0.0, o.max_iterations).x;
  return 0.0;
}

struct Window {
  EosStatus status = EosStatus::kOk;
  double a = 0.0, b = 0.0;  // edges in x
  bool a_is_theta_zero = false;
  int evaluations = 0;
};

/// The interval of x where `margin(x) > 0`, around the peak x_c.
template <class Margin>
Window find_window(Margin&& margin, double x_c, double x_theta0, const SolverOptions& o) {
  Window w;
  const double eps_x = 1e-13;
  const double x_min = x_theta0 + eps_x;
  const double peak = std::max(x_c, x_min);
  const double m_peak = margin(peak);
  w.evaluations = 1;
  if (!(m_peak > 0.0)) {
    w.status = EosStatus::kBelowColdCurve;
    return w;
  }
  double a, fa, b, fb;
  if (expand_to_sign_change(margin, peak, m_peak, -1.0, x_min, a, fa, b, fb)) {
    const RootResult r = brent(margin, b, a, fb, fa, kXTolerance, 0.0, o.max_iterations);
    w.a = margin(r.x) > 0.0 ? r.x : a;  // keep the edge on the admissible side
    w.evaluations += r.iterations;
  } else {
    w.a = x_min;  // admissible down to theta -> 0, where the gas pressure diverges
    w.a_is_theta_zero = true;
  }
  if (!expand_to_sign_change(margin, peak, m_peak, +1.0, kXMax, a, fa, b, fb)) {
    // Admissible up to the largest compression searched (very hot states): that is the edge.
    w.b = kXMax;
    w.evaluations += kExpansions;
    return w;
  }
  const RootResult r = brent(margin, a, b, fa, fb, kXTolerance, 0.0, o.max_iterations);
  w.b = margin(r.x) > 0.0 ? r.x : a;
  w.evaluations += r.iterations + 2;
  return w;
}

struct Balance {
  EosStatus status = EosStatus::kOk;
  int iterations = 0;
  double x = 0.0;
};

/// Balance root on the window; `gap` is the normalized pressure gap (NaN outside the window).
template <class Gap>
Balance balance(Gap&& gap, const Window& w, const SolverOptions& o) {
  Balance out;
  out.iterations = w.evaluations;
  if (w.status != EosStatus::kOk) {
    out.status = w.status;
    return out;
  }
  // The edges are zero-temperature states (or theta -> 0): the gap there is +1 on the expanded
  // side and -1 on the compressed side by construction, and need not be evaluated.
  const double fa = 1.0, fb = -1.0;
  const RootResult r = brent(gap, w.a, w.b, fa, fb, kXTolerance, 0.0, o.max_iterations);
  out.iterations += r.iterations;
  out.status = r.converged ? EosStatus::kOk : EosStatus::kNoConvergence;
  // A converged bracket whose gap did not vanish was not a sign change of the true gap.
  if (out.status == EosStatus::kOk && !(std::abs(gap(r.x)) < 1e-6))
    out.status = EosStatus::kNoEquilibrium;
  out.x = r.x;
  return out;
}

}  // namespace

EquilibriumPoint pte_state(const MixtureConstants& k, double rho, double e, double c,
                           const SolverOptions& options) {
  EquilibriumPoint out;
  if (!(std::isfinite(rho) && rho > 0.0 && std::isfinite(e))) {
    out.status = EosStatus::kBadInput;
    return out;
  }
  if (!(c > 0.0 && c < 1.0)) {
    out.status = EosStatus::kFractionOutOfRange;
    return out;
  }
  const SolidConstants& s = k.solid;
  const double cv_mix = c * k.gas.cv + (1.0 - c) * s.cv;
  auto rho2_of = [&](double x) { return s.rho0 * std::exp(x); };
  auto theta_of = [&](double x) { return 1.0 - rho * (1.0 - c) / rho2_of(x); };
  // At fixed theta both phase energies are linear in T (constant cv), so T is explicit; the gas
  // energy cv (T - T0) does not depend on its density.
  auto temperature = [&](double x) {
    const double rho2 = rho2_of(x);
    const double e2_T0 = solid_potential(s, rho2, solid_entropy(s, rho2, s.T0), 0.0).e;
    return s.T0 + (e - (1.0 - c) * e2_T0) / cv_mix;
  };
  auto gap = [&](double x) {
    const double T = temperature(x), theta = theta_of(x);
    if (!(T > 0.0 && theta > 0.0)) return std::nan("");
    const double rho1 = rho * c / theta, rho2 = rho2_of(x);
    const double p1 = (k.gas.gamma - 1.0) * k.gas.cv * rho1 * T;  // ideal gas, eq. 14
    const double p2 = thermo_from(solid_potential(s, rho2, solid_entropy(s, rho2, T), 0.0), rho2).p;
    return (p1 - p2) / (std::abs(p1) + std::abs(p2));
  };
  const double x_c = zero_cold_pressure(
      [&](double x) { return solid_cold_pressure(s, rho2_of(x), 0.0); }, options);
  const double x_theta0 = std::log(rho * (1.0 - c) / s.rho0);
  const Balance found = balance(gap, find_window(temperature, x_c, x_theta0, options), options);
  out.status =
      found.status == EosStatus::kBelowColdCurve ? EosStatus::kNoEquilibrium : found.status;
  out.iterations = found.iterations;
  if (out.status != EosStatus::kOk) return out;
  const double x = found.x;
  const double theta = theta_of(x), T = temperature(x);
  const double rho1 = rho * c / theta, rho2 = rho2_of(x);
  const double S1 = gas_entropy(k.gas, rho1, T), S2 = solid_entropy(s, rho2, T);
  out.isv = MixtureIsv{};
  out.isv.c = c;
  out.isv.theta = theta;
  out.isv.chi = c * S1 - (1.0 - c) * S2;  // eq. 6: S1 = (S + chi)/2c, S2 = (S - chi)/2(1-c)
  out.state = evaluate(k, rho, c * S1 + (1.0 - c) * S2, out.isv);
  if (out.state.status != EosStatus::kOk) out.status = out.state.status;
  return out;
}

EquilibriumPoint pe_state(const MixtureConstants& k, double rho, double e, const MixtureIsv& isv,
                          const SolverOptions& options) {
  EquilibriumPoint out;
  out.isv = isv;
  if (!(std::isfinite(rho) && rho > 0.0 && std::isfinite(e) && std::isfinite(isv.chi))) {
    out.status = EosStatus::kBadInput;
    return out;
  }
  if (!(isv.c > 0.0 && isv.c < 1.0)) {
    out.status = EosStatus::kFractionOutOfRange;
    return out;
  }
  const double c = isv.c;
  const SolidConstants& s = k.solid;
  auto rho2_of = [&](double x) { return s.rho0 * std::exp(x); };
  auto with_theta = [&](double x) {
    MixtureIsv t = isv;
    t.theta = 1.0 - rho * (1.0 - c) / rho2_of(x);
    return t;
  };
  // Energy above the cold limit at this theta (the B of mixture.cpp's energy form).
  auto margin = [&](double x) {
    const MixtureIsv t = with_theta(x);
    if (!(t.theta > 0.0)) return std::nan("");
    return e - cold_energy(k, split(rho, 0.0, t), c);
  };
  const double x_c = zero_cold_pressure(
      [&](double x) {
        const PhaseSplit ph = split(rho, 0.0, with_theta(x));
        return solid_cold_pressure(s, ph.rho2, ph.q2);
      },
      options);
  auto gap = [&](double x) {
    const MixtureIsv t = with_theta(x);
    const MixturePoint m = energy_form(k, rho, e, t, options);
    // Within a hair of the window's edges a phase temperature underflows: the zero-temperature
    // limit of the gap is then its sign, +1 on the expanded side of x_c and -1 beyond.
    if (m.status != EosStatus::kOk && m.status != EosStatus::kImaginarySoundSpeed)
      return x < x_c ? 1.0 : -1.0;
    return -m.Pi0 * rho / (std::abs(m.gas.p) + std::abs(m.solid.p));  // p1 - p2 + s2:rho2 e2
  };
  const double x_theta0 = std::log(rho * (1.0 - c) / s.rho0);
  const Balance found = balance(gap, find_window(margin, x_c, x_theta0, options), options);
  out.status =
      found.status == EosStatus::kBelowColdCurve ? EosStatus::kNoEquilibrium : found.status;
  out.iterations = found.iterations;
  if (out.status != EosStatus::kOk) return out;
  out.isv = with_theta(found.x);
  out.state = energy_form(k, rho, e, out.isv, options);
  if (out.state.status != EosStatus::kOk) out.status = out.state.status;
  return out;
}

}  // namespace ver::eos
