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

}  // namespace ver
