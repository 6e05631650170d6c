#include "driver_stub/hydro/materials/p_alpha.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "driver_stub/hydro/materials/p_alpha_root.hpp"

namespace ver::hydro {

PAlpha::PAlpha(const PAlphaParams& params, const PAlphaSolid& solid) : k_(params), solid_(solid) {
  rho0_ = k_.r0;
  if (!(rho0_ > 0.0 && rho0_ < solid_.rho0()))
    throw std::invalid_argument(fmt::format(
        "the porous density R0 = {} must lie in (0, RHOS = {}) g/cm3", rho0_, solid_.rho0()));
  alpha0_ = solid_.rho0() / rho0_;
  const SolidPoint ref = solid_.at(solid_.rho0(), 0.0);
  c0_ = std::sqrt(ref.cs2);
  k0_ = solid_.rho0() * ref.cs2;
  if (!(k_.ce > 0.0 && k_.ce <= c0_))
    throw std::invalid_argument(fmt::format(
        "CE = {:.6g} cm/s must lie in (0, {:.6g}], the solid's sound speed", k_.ce, c0_));
  if (!(k_.n > 0.0)) throw std::invalid_argument("the exponent N must be positive");
  const double p_init = initial_pressure();
  if (!(k_.pe > p_init))
    throw std::invalid_argument(fmt::format(
        "PE = {:.6g} dyn/cm2 must exceed the initial pressure p0/alpha0 = {:.6g}", k_.pe, p_init));
  if (!(k_.ps > k_.pe))
    throw std::invalid_argument(
        fmt::format("PS = {:.6g} must exceed PE = {:.6g} dyn/cm2", k_.ps, k_.pe));
  hslope_ = (k_.ce - c0_) / (c0_ * (alpha0_ - 1.0));
  // alpha_e: the elastic path from (p_init, alpha0) to Pe, RK4 in p
  const int steps = 4000;
  const double hp = (k_.pe - p_init) / steps;
  double a = alpha0_;
  for (int i = 0; i < steps; ++i) {
    const double k1 = elastic_slope(a);
    const double k2 = elastic_slope(a + 0.5 * hp * k1);
    const double k3 = elastic_slope(a + 0.5 * hp * k2);
    const double k4 = elastic_slope(a + hp * k3);
    a += hp / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  alpha_e_ = a;
  if (!(alpha_e_ > 1.0 && alpha_e_ <= alpha0_))
    throw std::invalid_argument(fmt::format(
        "the elastic path reaches alpha = {:.6g} at PE: lower PE or raise CE", alpha_e_));
  // the crush curve must be softer than the elastic path (plastic loading compacts faster than
  // elastic loading), else the elastic trial would pass below the curve
  for (int i = 1; i < 200; ++i) {
    const double p = k_.pe + (k_.ps - k_.pe) * i / 200.0;
    const double ac = crush_alpha(p);
    if (std::abs(elastic_slope(ac)) > std::abs(crush_slope(p)))
      throw std::invalid_argument(fmt::format(
          "at p = {:.6g} dyn/cm2 (alpha = {:.6g}) the elastic path compacts faster than the "
          "crush curve (|dalpha/dp| {:.3g} > {:.3g}): raise CE or steepen the curve (PS, N)",
          p, ac, std::abs(elastic_slope(ac)), std::abs(crush_slope(p))));
  }
}

double PAlpha::crush_alpha(double p) const {
  if (p <= k_.pe) return alpha_e_;
  if (p >= k_.ps) return 1.0;
  return 1.0 + (alpha_e_ - 1.0) * std::pow((k_.ps - p) / (k_.ps - k_.pe), k_.n);
}

double PAlpha::crush_slope(double p) const {
  if (p <= k_.pe || p >= k_.ps) return 0.0;
  const double x = (k_.ps - p) / (k_.ps - k_.pe);
  return -k_.n * (alpha_e_ - 1.0) * std::pow(x, k_.n - 1.0) / (k_.ps - k_.pe);
}

double PAlpha::elastic_slope(double alpha) const {
  const double h = 1.0 + (alpha - 1.0) * hslope_;
  return alpha * alpha / k0_ * (1.0 - 1.0 / (h * h));
}

PAlpha::Eval PAlpha::eval(double rho, double e, double alpha) const {
  const SolidPoint s = solid_.at(alpha * rho, e);
  Eval v;
  v.P = s.p / alpha;
  v.dPda = (rho * s.dpdr - v.P) / alpha;
  v.dPde = s.dpde / alpha;
  return v;
}

double PAlpha::pressure(double rho, double e, double alpha) const {
  return eval(rho, e, alpha).P;
}

PAlphaCell PAlpha::finish(double rho, double e, double alpha, double slope, PAlphaBranch branch,
                          int iterations) const {
  PAlphaCell c;
  c.alpha = alpha;
  c.branch = branch;
  c.iterations = iterations;
  const SolidPoint s = solid_.at(alpha * rho, e);
  c.p = s.p / alpha;
  c.T = s.T;
  if (!(s.T > 0.0)) {
    c.status = PAlphaStatus::kNonPositiveTemperature;
    return c;
  }
  if (!(s.cs2 > 0.0)) {
    c.status = PAlphaStatus::kUnstableSolid;
    return c;
  }
  c.cs = std::sqrt(s.cs2);  // frozen alpha: the solid's sound speed
  const double dPde = s.dpde / alpha;
  const double dPda = (rho * s.dpdr - c.p) / alpha;
  if (branch == PAlphaBranch::kPlateau) {
    c.dpde = 0.0;  // p = Pe while alpha runs down to alpha_e
  } else {
    // implicit differentiation along the branch dalpha = slope dp
    const double denom = 1.0 - slope * dPda;
    c.dpde = denom > 0.1 ? dPde / denom : dPde;
  }
  return c;
}

namespace {

/// A cell whose root solve ran out of iterations (reported, never used as a state).
PAlphaCell not_converged(double alpha, int iterations) {
  PAlphaCell bad;
  bad.status = PAlphaStatus::kNoConvergence;
  bad.alpha = alpha;
  bad.iterations = iterations;
  return bad;
}

}  // namespace

PAlphaCell PAlpha::cell(double rho, double e, double alpha_n, double p_n, ElasticRule rule) const {
  if (!(rho > 0.0) || !std::isfinite(e) || !std::isfinite(alpha_n) || !std::isfinite(p_n)) {
    PAlphaCell bad;
    bad.status = PAlphaStatus::kBadInput;
    bad.alpha = alpha_n;
    return bad;
  }
  const double an = std::clamp(alpha_n, 1.0, alpha0_);
  int iterations = 0;
  double a_el = an;
  double slope = 0.0;
  PAlphaBranch branch = PAlphaBranch::kElastic;
  if (rule == ElasticRule::kPath) {
    // trapezoidal path: alpha - alpha_n = (A(alpha_n) + A(alpha)) / 2 (P(alpha) - p_n)
    const double A_n = elastic_slope(an);
    const double dh = hslope_;
    const auto g = [&](double a, double& f, double& df) {
      const Eval v = eval(rho, e, a);
      const double h = 1.0 + (a - 1.0) * dh;
      const double A = elastic_slope(a);
      const double dA =
          2.0 * a / k0_ * (1.0 - 1.0 / (h * h)) + a * a / k0_ * 2.0 * dh / (h * h * h);
      const double Abar = 0.5 * (A_n + A);
      f = a - an - Abar * (v.P - p_n);
      df = 1.0 - Abar * v.dPda - 0.5 * dA * (v.P - p_n);
    };
    double f_hi = 0.0, f_lo = 0.0, d = 0.0;
    g(alpha0_, f_hi, d);
    g(1.0, f_lo, d);
    if (f_hi <= 0.0) {
      a_el = alpha0_;
      branch = PAlphaBranch::kCapped;
    } else if (f_lo >= 0.0) {
      a_el = 1.0;
    } else {
      const RootResult r = bracketed_newton(g, 1.0, alpha0_, an, kTolerance, kMaxIterations);
      iterations += r.iterations;
      if (!r.converged) {
        return not_converged(r.x, iterations);
      }
      a_el = r.x;
    }
    slope = elastic_slope(a_el);
  }
  // beyond the crush curve? then onto it
  const Eval v = eval(rho, e, a_el);
  const auto crush = [&](double a, double& f, double& df) {
    const Eval w = eval(rho, e, a);
    f = a - crush_alpha(w.P);
    df = 1.0 - crush_slope(w.P) * w.dPda;
  };
  const auto plateau = [&](double a, double& f, double& df) {
    const Eval w = eval(rho, e, a);
    f = w.P - k_.pe;
    df = w.dPda;
  };
  double hi = -1.0;  // upper end of the plastic bracket (none: elastic)
  bool on_plateau = false;
  if (a_el > alpha_e_) {
    if (v.P > k_.pe) {
      if (eval(rho, e, alpha_e_).P <= k_.pe) {
        on_plateau = true;
        hi = a_el;
      } else {
        hi = alpha_e_;
      }
    }
  } else if (a_el - crush_alpha(v.P) > 0.0) {
    hi = a_el;
  }
  if (hi > 0.0) {
    double a = 1.0;
    if (on_plateau) {
      const RootResult r = bracketed_newton(plateau, alpha_e_, hi, hi, kTolerance, kMaxIterations);
      iterations += r.iterations;
      a = r.x;
      if (!r.converged) {
        return not_converged(a, iterations);
      }
      return finish(rho, e, a, 0.0, PAlphaBranch::kPlateau, iterations);
    }
    double f1 = 0.0, d1 = 0.0;
    crush(1.0, f1, d1);
    if (f1 < 0.0) {
      const RootResult r = bracketed_newton(crush, 1.0, hi, hi, kTolerance, kMaxIterations);
      iterations += r.iterations;
      a = r.x;
      if (!r.converged) {
        return not_converged(a, iterations);
      }
    }
    return finish(rho, e, a, crush_slope(eval(rho, e, a).P), PAlphaBranch::kCrush, iterations);
  }
  return finish(rho, e, a_el, slope, branch, iterations);
}

int PAlpha::eos_block(int n, const double* rho, const double* e, const double* p_old, double* phi,
                      int ld, ElasticRule rule, bool store, double* p, double* T, double* cs,
                      double* dpde, PAlphaCell* failed) const {
  for (int i = 0; i < n; ++i) {
    double& ph = phi[static_cast<long>(ld) * i];
    const double pn = rule == ElasticRule::kPath ? p_old[i] : 0.0;
    const PAlphaCell c = cell(rho[i], e[i], 1.0 / ph, pn, rule);
    if (c.status != PAlphaStatus::kOk) {
      if (failed != nullptr) *failed = c;
      return i;
    }
    p[i] = c.p;
    T[i] = c.T;
    cs[i] = c.cs;
    dpde[i] = c.dpde;
    if (store) ph = 1.0 / c.alpha;
  }
  return -1;
}

double PAlpha::energy_at_temperature(double rho, double T) const {
  return solid_.energy_at(alpha0_ * rho, T);
}

double PAlpha::energy_at_pressure(double rho, double p) const {
  const SolidPoint s = solid_.at(alpha0_ * rho, 0.0);
  return (alpha0_ * p - s.p) / s.dpde;  // p_s is linear in e at fixed density
}

std::string describe(const PAlphaCell& c) {
  switch (c.status) {
    case PAlphaStatus::kOk:
      return "ok";
    case PAlphaStatus::kNoConvergence:
      return fmt::format(
          "P-alpha: the alpha-p iteration did not converge in {} iterations "
          "(last alpha = {:.9g})",
          c.iterations, c.alpha);
    case PAlphaStatus::kNonPositiveTemperature:
      return fmt::format(
          "P-alpha: the solid temperature {:.6g} eV is not positive (energy below "
          "the cold curve) at alpha = {:.6g}",
          c.T, c.alpha);
    case PAlphaStatus::kUnstableSolid:
      return fmt::format(
          "P-alpha: the solid is beyond its spinodal ((dp/drho)_S <= 0) at alpha "
          "= {:.6g}, p = {:.6g} dyn/cm2",
          c.alpha, c.p);
    case PAlphaStatus::kBadInput:
      return fmt::format("P-alpha: non-finite or non-positive input (alpha = {:.6g})", c.alpha);
  }
  return "P-alpha: unknown status";
}

}  // namespace ver::hydro
