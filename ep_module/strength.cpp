#include "ep_module/strength.hpp"

#include <algorithm>
#include <cmath>

namespace ver {
namespace {

double softplus(double x) {
  return x > 0.0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
}
double logistic(double x) {
  return x > 0.0 ? 1.0 / (1.0 + std::exp(-x)) : std::exp(x) / (1.0 + std::exp(x));
}

/// The return with its bracket searched first: unit steps down in u = ln s from ln s_trial until
/// g changes sign, then Newton in the bracket. The path for a root below s_trial / e.
ReturnSolve searched_return(const RelaxationFit& fit, double N0, double M, double G, double s_trial,
                            double dt, double tolerance, int max_iterations) {
  ReturnSolve out;
  const double u_trial = std::log(s_trial);
  // g(u) = u + ln(1 + dt/tau(e^u)) - ln s_trial: increasing in u, g(u_trial) >= 0.
  auto g_and_slope = [&](double u, double& slope) {
    const double s = std::exp(u);
    const double L = log_dt_over_tau(fit, N0, M, G, s, dt);
    const double m = M * s / (2.0 * G);
    slope = 1.0 + logistic(L) * (m / (N0 + m) + fit.D0 / s);
    return u + softplus(L) - u_trial;
  };
  double slope = 0.0;
  double hi = u_trial;
  double lo = hi - 1.0, g_lo = g_and_slope(lo, slope);
  for (int i = 0; i < kMaxBracketSteps && g_lo >= 0.0; ++i) {
    hi = lo;
    lo -= 1.0;
    g_lo = g_and_slope(lo, slope);
  }
  if (g_lo >= 0.0) return out;  // not bracketed: reported as not converged
  const RootResult r = newton_in_bracket(g_and_slope, lo, hi, hi, tolerance, max_iterations);
  out.iterations = r.iterations;
  out.converged = r.converged;
  // the root is <= s_trial; exp(ln x) may round up
  out.x = r.converged ? std::min(std::exp(r.x), s_trial) : std::exp(r.x);
  return out;
}

}  // namespace

double log_dt_over_tau(const RelaxationFit& fit, double N0, double M, double G, double s,
                       double dt) {
  // dt/tau = (dt/tau0) (N0 + M s/2G) exp(-D0/s)
  return std::log(dt / fit.tau0) + std::log(N0 + M * s / (2.0 * G)) - fit.D0 / s;
}

ReturnSolve stress_return(const RelaxationFit& fit, double N0, double M, double G, double s_trial,
                          double dt, double tolerance, int max_iterations) {
  ReturnSolve out;
  if (!(s_trial > 0.0) || dt == 0.0) {
    out.x = std::max(s_trial, 0.0);
    out.converged = true;
    return out;
  }
  // Unknown du = ln(s / s_trial) <= 0: g(du) = du + softplus(L), L = ln(dt/tau(s)) (eq. 15),
  // increasing in du, g(0) > 0. Newton from du = 0 (the elastic trial) in the bracket [-1, 0],
  // whose lower end is evaluated only when a step leaves the bracket (most returns are nearly
  // elastic and take one step); a root below s_trial / e takes the searched path. The iterate is
  // accepted when the step that produced it is below the tolerance, without evaluating g there.
  const double log_dt_tau0 = std::log(dt / fit.tau0);
  auto g_and_slope = [&](double du, double& slope) {
    const double s = du == 0.0 ? s_trial : s_trial * std::exp(du);
    const double m = M * s / (2.0 * G);
    const double L = log_dt_tau0 + std::log(N0 + m) - fit.D0 / s;
    const double t = std::exp(-std::abs(L));  // softplus and logistic from one exponential
    const double sigma = L > 0.0 ? 1.0 / (1.0 + t) : t / (1.0 + t);
    slope = 1.0 + sigma * (m / (N0 + m) + fit.D0 / s);
    return du + std::max(L, 0.0) + std::log1p(t);
  };
  double x = 0.0, slope = 0.0;
  double g = g_and_slope(x, slope);
  double lo = -1.0, hi = 0.0;
  bool lo_checked = false;  // g(lo) < 0 verified
  for (int it = 1; it <= max_iterations && g != 0.0; ++it) {
    out.iterations = it;
    double next = x - g / slope;
    if (!(next >= lo && next <= hi)) {
      if (!lo_checked) {
        double slope_lo = 0.0;
        if (g_and_slope(lo, slope_lo) >= 0.0)
          return searched_return(fit, N0, M, G, s_trial, dt, tolerance, max_iterations);
        lo_checked = true;
      }
      if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    }
    const double dx = next - x;
    x = next;
    if (std::abs(dx) <= tolerance) {
      g = 0.0;
      break;
    }
    g = g_and_slope(x, slope);
    if (g < 0.0) {
      lo = x;
      lo_checked = true;
    } else {
      hi = x;
    }
  }
  out.converged = g == 0.0;
  out.x = x == 0.0 ? s_trial : s_trial * std::exp(x);  // <= s_trial: x <= 0
  return out;
}

}  // namespace ver
