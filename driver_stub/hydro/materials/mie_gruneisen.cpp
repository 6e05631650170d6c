#include "driver_stub/hydro/materials/mie_gruneisen.hpp"

#include <algorithm>
#include <cmath>

namespace ver::hydro {

namespace {

struct Reference {
  double p, dp, e, de;  // p_ref, e_ref and their derivatives in mu
};

/// The Hugoniot (mu >= 0) or the linear extension (mu < 0) and the energy on it.
Reference reference(const MieGruneisenParams& k, double mu) {
  const double big_k = k.rho0 * k.c0 * k.c0;
  Reference r{};
  if (mu >= 0.0) {
    const double w = 1.0 - (k.s - 1.0) * mu;
    const double f = mu * (1.0 + mu);
    r.p = big_k * f / (w * w);
    r.dp = big_k * ((1.0 + 2.0 * mu) * w + 2.0 * (k.s - 1.0) * f) / (w * w * w);
  } else {
    r.p = big_k * mu;
    r.dp = big_k;
  }
  const double g = mu / (1.0 + mu);  // rho0 (v0 - v)
  const double dg = 1.0 / ((1.0 + mu) * (1.0 + mu));
  r.e = 0.5 * r.p * g / k.rho0;
  r.de = 0.5 * (r.dp * g + r.p * dg) / k.rho0;
  return r;
}

double pressure(const MieGruneisenParams& k, double eta, double e) {
  const Reference r = reference(k, eta - 1.0);
  return r.p + k.rho0 * k.gamma0 * (e - r.e);
}

}  // namespace

MieGruneisen::MieGruneisen(const MieGruneisenParams& params) : k_(params) {
  // e_s(eta) on the isentrope through (rho0, e = 0): de/deta = p / (rho0 eta^2), RK4 from
  // eta = 1 (a grid node, so that the reference state is exact) both ways.
  h_ = 5e-4;
  const double limit = k_.s > 1.0 ? std::min(3.0, 1.0 + 0.9 / (k_.s - 1.0)) : 3.0;
  const int below = static_cast<int>(0.7 / h_), above = static_cast<int>((limit - 1.0) / h_);
  eta_lo_ = 1.0 - below * h_;
  eta_hi_ = 1.0 + above * h_;
  es_.assign(static_cast<std::size_t>(below + above) + 1, 0.0);
  const auto rhs = [&](double eta, double e) {
    return pressure(k_, eta, e) / (k_.rho0 * eta * eta);
  };
  for (const int dir : {1, -1}) {
    double e = 0.0;
    const double dh = dir * h_;
    const int steps = dir > 0 ? above : below;
    for (int k = 0; k < steps; ++k) {
      const double eta = 1.0 + k * dh;
      const double a = rhs(eta, e), b = rhs(eta + dh / 2, e + dh / 2 * a),
                   c = rhs(eta + dh / 2, e + dh / 2 * b), d = rhs(eta + dh, e + dh * c);
      e += dh / 6 * (a + 2 * b + 2 * c + d);
      es_[static_cast<std::size_t>(below + dir * (k + 1))] = e;
    }
  }
}

double MieGruneisen::isentrope_energy(double eta) const {
  const double x = std::clamp((eta - eta_lo_) / h_, 0.0, static_cast<double>(es_.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), es_.size() - 2);
  const double f = x - static_cast<double>(i);
  return es_[i] + f * (es_[i + 1] - es_[i]);
}

double MieGruneisen::energy_at(double rho, double T) const {
  const double eta = rho / k_.rho0;
  const double ts = k_.t0 * std::exp(k_.gamma0 * (1.0 - 1.0 / eta));
  return isentrope_energy(eta) + k_.cv * (T - ts);
}

int MieGruneisen::energy_block(int n, const double* rho, const double* e, double* p, double* T,
                               double* cs, double* dpde) const {
  int bad = -1;
  const double rg = k_.rho0 * k_.gamma0;
  for (int i = 0; i < n; ++i) {
    const double eta = rho[i] / k_.rho0;
    if (!(eta > 0.0) || !(eta < eta_hi_) || !std::isfinite(e[i])) {
      if (bad < 0) bad = i;
      continue;
    }
    const double mu = eta - 1.0;
    const Reference r = reference(k_, mu);
    p[i] = r.p + rg * (e[i] - r.e);
    const double dpdrho = (r.dp - rg * r.de) / k_.rho0;
    const double c2 = dpdrho + p[i] / (rho[i] * rho[i]) * rg;
    cs[i] = std::sqrt(std::max(c2, 1e-4 * k_.c0 * k_.c0));
    dpde[i] = rg;
    const double ts = k_.t0 * std::exp(k_.gamma0 * (1.0 - 1.0 / eta));
    T[i] = std::max(ts + (e[i] - isentrope_energy(eta)) / k_.cv, 0.0);
  }
  return bad;
}

}  // namespace ver::hydro
