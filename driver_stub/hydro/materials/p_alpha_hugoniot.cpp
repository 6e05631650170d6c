#include "driver_stub/hydro/materials/p_alpha_hugoniot.hpp"

#include <cmath>

#include "driver_stub/hydro/materials/p_alpha_root.hpp"

namespace ver::hydro {

PAlphaHugoniotPoint p_alpha_hugoniot_at_pressure(const PAlpha& model, double e0, double p) {
  PAlphaHugoniotPoint h;
  h.p = p;
  const double r00 = model.rho0();
  const double p00 = model.initial_pressure();
  const double alpha = model.crush_alpha(p);
  h.alpha = alpha;
  const PAlphaSolid& solid = model.solid();
  const auto g = [&](double rs, double& f, double& df) {
    const double e = e0 + 0.5 * (p + p00) * (1.0 / r00 - alpha / rs);
    const SolidPoint s = solid.at(rs, e);
    f = s.p - alpha * p;
    df = s.dpdr + s.dpde * 0.5 * (p + p00) * alpha / (rs * rs);
  };
  double lo = alpha * r00, hi = 2.0 * solid.rho0();
  double f = 0.0, df = 0.0;
  g(lo, f, df);
  if (f > 0.0) return h;          // no compression to p from here
  for (int i = 0; i < 60; ++i) {  // bracket: grow hi until the solid is above alpha p
    g(hi, f, df);
    if (f > 0.0) break;
    hi *= 1.5;
  }
  if (!(f > 0.0)) return h;
  const RootResult r = bracketed_newton(g, lo, hi, 0.5 * (lo + hi), 1e-13 * hi, 200);
  if (!r.converged) return h;
  h.rho = r.x / alpha;
  h.e = e0 + 0.5 * (p + p00) * (1.0 / r00 - 1.0 / h.rho);
  h.up = std::sqrt((p - p00) * (1.0 / r00 - 1.0 / h.rho));
  h.us = h.up / (1.0 - r00 / h.rho);
  h.ok = true;
  return h;
}

PAlphaHugoniotPoint p_alpha_hugoniot_at_velocity(const PAlpha& model, double e0, double up) {
  // up(p) grows with p: bisection in log p between just above Pe and a large pressure
  double lo = std::log(model.params().pe * (1.0 + 1e-9));
  double hi = std::log(1e14);  // 10 TPa
  PAlphaHugoniotPoint best;
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    const PAlphaHugoniotPoint h = p_alpha_hugoniot_at_pressure(model, e0, std::exp(mid));
    if (!h.ok) return h;
    best = h;
    (h.up > up ? hi : lo) = mid;
  }
  return best;
}

}  // namespace ver::hydro
