#include "eos_module/hugoniot.hpp"

#include <cmath>

#include "common/roots.hpp"
#include "eos_module/phases.hpp"

namespace ver::eos {
namespace {

constexpr double kRootTolerance = 1e-15;  // in ln(rho2) and ln(T)

/// Solid density on the isotherm T at pressure p (zero strain); NaN when none is found.
double solid_density_on_isotherm(const SolidConstants& s, double T, double p, int max_iterations) {
  auto gap = [&](double x) {
    const double rho2 = std::exp(x);
    return thermo_from(solid_potential(s, rho2, solid_entropy(s, rho2, T), 0.0), rho2).p - p;
  };
  double a = std::log(s.rho0), fa = gap(a);
  double b = a, fb = fa;
  const double step = fa < 0.0 ? std::log(1.5) : -std::log(1.2);
  for (int i = 0; i < kMaxBracketSteps && (fa < 0.0) == (fb < 0.0); ++i) {
    a = b;
    fa = fb;
    b += step;
    fb = gap(b);
  }
  if ((fa < 0.0) == (fb < 0.0)) return std::nan("");
  const RootResult r = brent(gap, a, b, fa, fb, kRootTolerance, 0.0, max_iterations);
  return r.converged ? std::exp(r.x) : std::nan("");
}

struct ShockedState {
  double rho1, rho2, v, e;
};

ShockedState shocked_state(const MixtureConstants& k, const HugoniotOrigin& o, double p, double T,
                           int max_iterations) {
  ShockedState st{};
  st.rho2 = solid_density_on_isotherm(k.solid, T, p, max_iterations);
  const double m2 = 1.0 - o.c0;
  st.v = m2 / st.rho2;
  st.e = m2 * solid_potential(k.solid, st.rho2, solid_entropy(k.solid, st.rho2, T), 0.0).e;
  if (o.c0 > 0.0) {
    st.rho1 = p / ((k.gas.gamma - 1.0) * k.gas.cv * T);  // ideal gas, eq. 14
    st.v += o.c0 / st.rho1;
    st.e += o.c0 * gas_potential(k.gas, st.rho1, gas_entropy(k.gas, st.rho1, T)).e;
  }
  return st;
}

}  // namespace

HugoniotOrigin origin(const MixtureConstants& k, HugoniotKind kind, double rho0_porous,
                      double c0_porous) {
  if (kind == HugoniotKind::kSolid) return {k.solid.rho0, 0.0};
  return {rho0_porous, c0_porous};
}

HugoniotPoint hugoniot_point(const MixtureConstants& k, const HugoniotOrigin& o, double p,
                             const SolverOptions& options) {
  HugoniotPoint out;
  out.p = p;
  const double p0 = k.solid.p0;
  if (!(std::isfinite(p) && p > p0 && o.rho0 > 0.0 && o.c0 >= 0.0 && o.c0 < 1.0)) {
    out.status = EosStatus::kBadInput;
    return out;
  }
  const double v0 = 1.0 / o.rho0;
  // Rankine-Hugoniot energy residual at temperature T; increasing in T (cv > 0, expansion > 0).
  auto residual = [&](double lnT) {
    const ShockedState st = shocked_state(k, o, p, std::exp(lnT), options.max_iterations);
    return (st.e - 0.5 * (p + p0) * (v0 - st.v)) / (0.5 * (p + p0) * v0);
  };
  double lo = std::log(k.solid.T0), f_lo = residual(lo);
  for (int i = 0; i < 60 && f_lo > 0.0; ++i) f_lo = residual(lo -= std::log(2.0));
  double hi = lo + std::log(2.0), f_hi = residual(hi);
  for (int i = 0; i < 60 && f_hi < 0.0; ++i) f_hi = residual(hi += std::log(2.0));
  if (!(f_lo <= 0.0 && f_hi >= 0.0)) {
    out.status = EosStatus::kNoEquilibrium;
    return out;
  }
  const RootResult r =
      brent(residual, lo, hi, f_lo, f_hi, kRootTolerance, 0.0, options.max_iterations);
  out.iterations = r.iterations;
  out.T = std::exp(r.x);
  const ShockedState st = shocked_state(k, o, p, out.T, options.max_iterations);
  if (!r.converged || !std::isfinite(st.v)) {
    out.status = EosStatus::kNoConvergence;
    return out;
  }
  out.rho = 1.0 / st.v;
  out.rho2 = st.rho2;
  out.e = st.e;
  out.theta = o.c0 > 0.0 ? o.c0 * out.rho / st.rho1 : 0.0;
  out.up = std::sqrt((p - p0) * (v0 - st.v));
  out.Us = v0 * std::sqrt((p - p0) / (v0 - st.v));
  return out;
}

std::vector<HugoniotPoint> hugoniot(const MixtureConstants& k, const HugoniotOrigin& o,
                                    double p_min, double p_max, int n,
                                    const SolverOptions& options) {
  std::vector<HugoniotPoint> points;
  if (n < 2 || !(p_min > 0.0 && p_max > p_min)) return points;
  points.reserve(static_cast<std::size_t>(n));
  const double ratio = std::log(p_max / p_min) / (n - 1);
  for (int i = 0; i < n; ++i)
    points.push_back(hugoniot_point(k, o, p_min * std::exp(ratio * i), options));
  return points;
}

}  // namespace ver::eos
