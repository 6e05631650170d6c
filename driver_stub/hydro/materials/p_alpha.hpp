// Herrmann's P-alpha porosity model (Herrmann 1969, with Carroll and Holt's 1/alpha, 1972) over
// the VER model's solid (p_alpha_solid.hpp): the comparator of report 5.4 (docs/palpha.md).
//   distension alpha = rho_s / rho, alpha0 = rho0s / rho0; no gas in the pores, e_s = e;
//   p = p_s(alpha rho, e) / alpha;
//   crush curve (plastic loading, Pe <= p <= Ps):
//     alpha_c(p) = 1 + (alpha_e - 1) ((Ps - p) / (Ps - Pe))^n,  alpha_c = 1 for p >= Ps;
//   elastic path (loading below the curve, unloading, reloading; Jutzi et al. 2008):
//     dalpha/dp = alpha^2 / K0 (1 - 1/h(alpha)^2),
//     h(alpha) = 1 + (alpha - 1) (ce - c0) / (c0 (alpha0 - 1))   (c(alpha) = c0 h: c0 at
//     alpha = 1, the porous elastic sound speed ce at alpha0), K0 = rho0s c0^2;
//   alpha_e: the elastic path from (p(alpha0), alpha0) to Pe, integrated at set-up.
// Per cell the coupling alpha <-> p is solved implicitly: first the elastic trial (the path in
// its trapezoidal incremental form from (alpha_n, p_n), or alpha frozen), then, if the trial
// lies beyond the crush curve, the plastic state on the curve. Both are bracketed in [1, alpha0]
// (bracketed_newton: tolerance, cap, bisection safeguard). alpha never exceeds alpha0.
#pragma once

#include <string>

#include "driver_stub/hydro/materials/p_alpha_solid.hpp"

namespace ver::hydro {

/// mat<N> palpha <ROW> [R0= PE= PS= N= CE=]: Herrmann's P-alpha porosity over the solid EOS of
/// eq. 11 with the constants of VP_data row ROW (docs/palpha.md). Host units.
struct PAlphaParams {
  double r0 = 0.0;  // porous density rho0, g/cm3 (0: the row's RHO)
  double pe = 0.0;  // elastic limit Pe, dyn/cm2 (required)
  double ps = 0.0;  // full-compaction pressure Ps, dyn/cm2 (required)
  double n = 2.0;   // crush-curve exponent
  double ce = 0.0;  // elastic (bulk) sound speed of the porous material at rho0, cm/s (required)
};

/// How the elastic trial moves alpha: along the path from (alpha_n, p_n) (the Lagrangian step)
/// or not at all (the end-of-cycle EOS on the remapped state: only the crush curve applies).
enum class ElasticRule { kPath, kFrozen };

/// Which branch a cell ended on.
enum class PAlphaBranch { kElastic, kCrush, kPlateau, kCapped };

enum class PAlphaStatus {
  kOk = 0,
  kNoConvergence,
  kNonPositiveTemperature,
  kUnstableSolid,
  kBadInput
};

/// The result of one cell.
struct PAlphaCell {
  double alpha = 1.0;
  double p = 0.0, T = 0.0, cs = 0.0;
  double dpde = 0.0;  // (dp/de)_rho along the branch the cell is on (the energy predictor's slope)
  PAlphaBranch branch = PAlphaBranch::kElastic;
  PAlphaStatus status = PAlphaStatus::kOk;
  int iterations = 0;
};

class PAlpha {
 public:
  static constexpr double kTolerance = 1e-12;  // on alpha (absolute; alpha is O(1 .. 10))
  static constexpr int kMaxIterations = 100;

  PAlpha() = default;
  /// The model from its parameters and the solid. Throws std::invalid_argument with the reason
  /// when the parameters are inconsistent (the caller names the deck line).
  PAlpha(const PAlphaParams& params, const PAlphaSolid& solid);

  /// One cell: density rho, energy e, alpha and p at the start of the step.
  PAlphaCell cell(double rho, double e, double alpha_n, double p_n, ElasticRule rule) const;

  /// n cells: alpha from the solid volume fraction phi = 1/alpha (xv, leading dimension ld),
  /// p_old the pressures at the start of the step (unused when frozen). Writes p, T, cs, dpde;
  /// with `store` also phi. Returns the index of the first failed cell (its status in *status),
  /// or -1.
  int eos_block(int n, const double* rho, const double* e, const double* p_old, double* phi, int ld,
                ElasticRule rule, bool store, double* p, double* T, double* cs, double* dpde,
                PAlphaCell* failed) const;

  // the curves
  double crush_alpha(double p) const;                         // alpha_c(p) (alpha_e below Pe)
  double crush_slope(double p) const;                         // dalpha_c/dp
  double elastic_slope(double alpha) const;                   // dalpha/dp on the elastic path
  double pressure(double rho, double e, double alpha) const;  // p_s(alpha rho, e) / alpha

  double alpha0() const { return alpha0_; }
  double alpha_e() const { return alpha_e_; }
  double rho0() const { return rho0_; }
  double initial_pressure() const { return solid_.p0() / alpha0_; }
  const PAlphaParams& params() const { return k_; }
  const PAlphaSolid& solid() const { return solid_; }
  /// Specific energy of the porous material at (rho, T) / (rho, p) with alpha = alpha0.
  double energy_at_temperature(double rho, double T) const;
  double energy_at_pressure(double rho, double p) const;

 private:
  struct Eval {
    double P = 0.0, dPda = 0.0, dPde = 0.0;
  };
  Eval eval(double rho, double e, double alpha) const;
  PAlphaCell finish(double rho, double e, double alpha, double slope, PAlphaBranch branch,
                    int iterations) const;

  PAlphaParams k_;
  PAlphaSolid solid_;
  double rho0_ = 0.0, alpha0_ = 1.0, alpha_e_ = 1.0, c0_ = 0.0, k0_ = 0.0, hslope_ = 0.0;
};

/// A readable text of a failed cell (for the cycle's failure message).
std::string describe(const PAlphaCell& c);

}  // namespace ver::hydro
