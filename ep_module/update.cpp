#include "ep_module/update.hpp"

#include <cmath>
#include <limits>

#include "common/roots.hpp"
#include "eos_module/phases.hpp"
#include "ep_module/compaction.hpp"
#include "ep_module/coupled_kinetics.hpp"
#include "ep_module/frame.hpp"
#include "ep_module/heat_exchange.hpp"
#include "ep_module/strength.hpp"

namespace ver {

const char* describe(UpdateStatus status) {
  switch (status) {
    case UpdateStatus::kOk:
      return "ok";
    case UpdateStatus::kBadInput:
      return "non-finite or out-of-range argument";
    case UpdateStatus::kEosFailure:
      return "the state at n+1 is outside the EOS range";
    case UpdateStatus::kNoConvergence:
      return "an iteration of the update reached its cap";
  }
  return "unknown status";
}

UpdateConstants update_constants(const Material& m) {
  UpdateConstants k;
  k.eos = m.eos;
  k.strength = {m.dc.compression, m.dc.tension, m.input[Key::AN2], m.input[Key::AM2]};
  k.compaction = {m.input[Key::TET00], m.input[Key::PCR], m.input[Key::ANCR], m.input[Key::PSI00]};
  k.heat = {m.input[Key::AKG], m.input[Key::AKS], m.input[Key::AHTS], m.input[Key::D0]};
  return k;
}

namespace {

using eos::Deviator5;

bool finite(const Deviator5& d) {
  for (double x : d)
    if (!std::isfinite(x)) return false;
  return true;
}

bool valid(const CellInput& in, const CeIsv& isv) {
  for (double x : in.D)
    if (!std::isfinite(x)) return false;
  return std::isfinite(in.dt) && in.dt >= 0.0 && std::isfinite(in.rho_new) && in.rho_new > 0.0 &&
         std::isfinite(in.p_old) && isv.c > 0.0 && isv.c < 1.0 && isv.theta > 0.0 &&
         isv.theta < 1.0 && std::isfinite(isv.chi) && finite(isv.e) && finite(isv.lambda) &&
         std::isfinite(isv.rho_old) && isv.rho_old > 0.0 && std::isfinite(isv.S_old);
}

struct HeatStep {
  double chi = 0.0;
  int iterations = 0;
  bool converged = true;
};

/// A trial theta: chi at n+1 by the heat-exchange level, and the forces there.
struct Trial {
  eos::Forces forces;    // at the new chi
  double Psi_old = 0.0;  // Psi at chi_n (same theta)
  HeatStep heat;
};

Trial trial(const Frame& f, double theta) {
  Trial t;
  const eos::Forces at_old_chi = eos::forces(f.k.eos, f.rho, f.S, trial_isv(f, theta, f.chi_old));
  t.heat.chi = f.chi_old;
  t.Psi_old = at_old_chi.Psi;
  if (f.levels.heat == HeatExchange::kAdiabatic || at_old_chi.status != eos::EosStatus::kOk) {
    t.forces = at_old_chi;
    return t;
  }
  const double r_n = at_old_chi.r;
  const double kappa = ratio_slope(f);
  double r = 0.0;  // kEquilibrium: T1 = T2
  if (f.levels.heat == HeatExchange::kKinetic) {
    const double beta = 2.0 * kappa * f.dt * heat_transfer_coefficient(f.k.heat, theta) / f.rho;
    const RatioSolve s = solve_temperature_ratio(r_n, beta, f.levels.solver.tolerance,
                                                 f.levels.solver.max_iterations);
    r = s.x;
    t.heat.iterations = s.iterations;
    t.heat.converged = s.converged;
  }
  t.heat.chi = f.chi_old + (r - r_n) / kappa;
  t.forces = eos::shift_chi(f.k.eos, at_old_chi, f.rho, f.c, t.heat.chi - f.chi_old);
  return t;
}

bool usable(const eos::Forces& f) {
  return f.status == eos::EosStatus::kOk;
}

struct CompactionStep {
  double theta = 0.0;
  double Pi0_old = 0.0;  // Pi0 at theta_n (equilibrium level: for the dissipation)
  int iterations = 0;
  int heat_iterations = 0;
  bool converged = true;
};

/// Brent on [a, b] for residual(theta), with fa, fb of opposite signs.
template <class Residual>
CompactionStep refine(const Frame& f, Residual&& residual, double a, double b, double fa,
                      double fb) {
  CompactionStep out;
  const double x_tol = f.levels.solver.tolerance * std::min(f.theta_old, 1.0 - f.theta_old);
  const RootResult r = brent(residual, a, b, fa, fb, x_tol, 0.0, f.levels.solver.max_iterations);
  out.theta = r.x;
  out.iterations = r.iterations;
  out.converged = r.converged;
  return out;
}

/// Kinetic compaction: G(theta) = theta - theta_n + dt Pi0(theta) psi0(theta) = 0 (eq. 4, 9, 23,
/// backward Euler). Its root lies between theta0(p) and theta_n when Pi0 > 0 (pores close) and
/// between theta_n and 1 when Pi0 < 0 (the gas pushes them open).
CompactionStep kinetic_compaction(const Frame& f, double theta0, bool& failed) {
  int heat_its = 0;
  auto G = [&](double theta) {
    const Trial t = trial(f, theta);
    heat_its += t.heat.iterations;
    if (!usable(t.forces) || !t.heat.converged) failed = true;
    return theta - f.theta_old + f.dt * t.forces.Pi0 * psi0(f.k.compaction, theta, theta0);
  };
  CompactionStep out;
  out.theta = f.theta_old;
  const double g_old = G(f.theta_old);
  if (g_old == 0.0 || failed) {
    out.heat_iterations = heat_its;
    return out;
  }
  double a, b, fa, fb;
  if (g_old > 0.0) {
    a = std::max(theta0, 0.0);
    if (a <= 0.0) a = 0.5 * f.theta_old;
    fa = G(a);
    for (int i = 0; i < kMaxBracketSteps && fa >= 0.0; ++i)
      fa = G(a *= 0.5);  // only when theta0 == 0
    b = f.theta_old;
    fb = g_old;
  } else {
    a = f.theta_old;
    fa = g_old;
    b = f.theta_old + 0.5 * (1.0 - f.theta_old);
    fb = G(b);
    for (int i = 0; i < kMaxBracketSteps && fb <= 0.0; ++i) fb = G(b = 1.0 - 0.5 * (1.0 - b));
  }
  out = refine(f, G, a, b, fa, fb);
  out.heat_iterations = heat_its;
  return out;
}

/// Instantaneous pressure equilibrium: the psi00 -> inf limit of the kinetic, so theta moves to
/// the root of Pi0 = 0 but, as in eq. 23, never below theta0(p) and not at all from theta_n <=
/// theta0(p).
CompactionStep equilibrium_compaction(const Frame& f, double theta0, bool& failed) {
  CompactionStep out;
  out.theta = f.theta_old;
  if (!(f.theta_old > theta0)) return out;
  int heat_its = 0;
  auto Pi0 = [&](double theta) {
    const Trial t = trial(f, theta);
    heat_its += t.heat.iterations;
    if (!usable(t.forces) || !t.heat.converged) failed = true;
    return t.forces.Pi0 * f.rho / (std::abs(t.forces.p1) + std::abs(t.forces.p2));
  };
  const double p_old = Pi0(f.theta_old);
  out.Pi0_old = trial(f, f.theta_old).forces.Pi0;
  if (p_old == 0.0 || failed) return out;
  double a, b, fa, fb;
  if (p_old > 0.0) {  // compaction: Pi0 rises with theta, so search below
    b = f.theta_old;
    fb = p_old;
    a = std::max(theta0, 0.5 * f.theta_old);
    fa = Pi0(a);
    for (int i = 0; i < kMaxBracketSteps && fa > 0.0 && a > theta0; ++i)
      fa = Pi0(a = std::max(theta0, 0.5 * a));
    if (fa > 0.0) {  // stopped by theta0(p) before Pi0 vanished
      out.theta = a;
      out.heat_iterations = heat_its;
      return out;
    }
  } else {
    a = f.theta_old;
    fa = p_old;
    b = f.theta_old + 0.5 * (1.0 - f.theta_old);
    fb = Pi0(b);
    for (int i = 0; i < kMaxBracketSteps && fb < 0.0; ++i) fb = Pi0(b = 1.0 - 0.5 * (1.0 - b));
  }
  auto negated = [&](double theta) { return -Pi0(theta); };  // refine wants fa, fb of any sign
  const double Pi0_old = out.Pi0_old;
  out = refine(f, negated, a, b, -fa, -fb);
  out.Pi0_old = Pi0_old;
  out.heat_iterations = heat_its;
  return out;
}

/// 5-storage deviatoric part of the 6-component symmetric tensor D.
Deviator5 deviatoric(const Sym6& D) {
  const double tr3 = (D[0] + D[1] + D[2]) / 3.0;
  return {D[0] - tr3, D[1] - tr3, D[3], D[4], D[5]};
}

Sym6 full(const Deviator5& s) {
  return {s[0], s[1], -(s[0] + s[1]), s[2], s[3], s[4]};
}

/// The solid's strain after the implicit return (eq. 15) from the elastic trial a*, with shear
/// modulus G2 at the density rho (s2 = 2 G2 rho a, eq. 13).
struct Returned {
  Deviator5 a{};
  double s = 0.0, s_trial = 0.0, to_stress = 0.0;
  int iterations = 0;
  bool converged = true;
};

Returned returned_strain(const UpdateConstants& k, const ModelLevels& levels, const CellInput& in,
                         double G2, const Deviator5& a_trial) {
  Returned out;
  out.to_stress = 2.0 * G2 * in.rho_new;
  out.s_trial = out.to_stress * std::sqrt(eos::contract(a_trial, a_trial));
  const RelaxationFit& fit = in.p_old < 0.0 ? k.strength.tension : k.strength.compression;
  const ReturnSolve r = stress_return(fit, k.strength.N0, k.strength.M, G2, out.s_trial, in.dt,
                                      levels.solver.tolerance, levels.solver.max_iterations);
  out.s = r.x;
  out.iterations = r.iterations;
  out.converged = r.converged;
  const double scale = out.s_trial > 0.0 ? r.x / out.s_trial : 1.0;
  for (int i = 0; i < 5; ++i) out.a[i] = scale * a_trial[i];
  return out;
}

}  // namespace

Frame kinetics_frame(const UpdateConstants& k, const ModelLevels& levels, const CellInput& in,
                     const CeIsv& isv) {
  Frame f{k, levels, in.rho_new, isv.S_old, in.dt, isv.theta, isv.chi, {}, isv.c};
  for (int i = 0; i < 5; ++i) f.a[i] = isv.e[i] - isv.theta * isv.lambda[i];  // rho2 e2 = rho a
  return f;
}

bool predict_strain(Frame& f, const CellInput& in, const CeIsv& isv, Deviator5& a_trial,
                    int& iterations) {
  // The solid's elastic trial strain, a* = a_n + dt D'/rho_{n+1/2}, and its return with G2 at
  // (rho_{n+1}, theta_n): the frame's strain at n+1. Pi0 carries the strain-energy term
  // s2 : rho2 e2 / rho (eq. 8), which nearly cancels p2 - p1 on an elastic path; evaluated at
  // the strain of n with the density of n+1 (a state off the path) it is off by O(dt) and the
  // backward-Euler theta then moves against the force the energy sees: entropy falls.
  iterations = 0;
  a_trial = f.a;
  if (!f.levels.strength) return true;
  const double rho_half = 0.5 * (isv.rho_old + in.rho_new);
  const Deviator5 Dd = deviatoric(in.D);
  for (int i = 0; i < 5; ++i) a_trial[i] = f.a[i] + in.dt * Dd[i] / rho_half;
  const double rho2 = in.rho_new * (1.0 - isv.c) / (1.0 - isv.theta);
  const Returned predicted =
      returned_strain(f.k, f.levels, in, eos::solid_shear_modulus(f.k.eos.solid, rho2), a_trial);
  iterations = predicted.iterations;
  if (!predicted.converged) return false;
  f.a = predicted.a;
  return true;
}

namespace {

/// Trial entropies of the frame's bracket search that may fail (update_cell) before the frame at
/// S_n is used.
constexpr int kMaxTrialFailures = 8;

/// The largest |g| relative to |g(S_n)| at which the frame's entropy solve, converged in its
/// bracket, is taken for a root (update_cell); its tolerance is sqrt(NTOL) = 3e-7 of it.
constexpr double kMaxJumpShare = 1e-3;

/// The strain prediction of a cell (step 0): the frame's strain at n+1 and the elastic trial.
struct Predicted {
  Deviator5 a_trial{};
  int iterations = 0;
  bool converged = true;
};

/// Steps 1-4 of the update in the frame `f` (rho_{n+1}, its entropy f.S, the strain predicted
/// at n+1): `isv` holds the state at n and is not changed; the extra variables at n+1 go into
/// `next`.
CellResult update_in_frame(const Frame& f, const Predicted& pred, const CellInput& in,
                           const CeIsv& isv, CeIsv& next) {
  const UpdateConstants& k = f.k;
  const ModelLevels& levels = f.levels;
  const Deviator5& a_trial = pred.a_trial;
  CellResult out;

  // 1-2. theta and chi at n+1 (VEREXD). The full model (kinetic compaction and kinetic heat
  // exchange) by one Newton system in (theta, r); the other levels, and the full model when that
  // Newton does not converge (counted in `fallbacks`), by the nested scalar solves: a bracketed
  // solve in theta over the level's heat exchange at every trial theta.
  const double theta0 = theta0_of_pressure(k.compaction, in.p_old);
  const bool full_kinetics = levels.coupled && levels.compaction == Compaction::kKinetic &&
                             levels.heat == HeatExchange::kKinetic;
  CompactionStep cs;
  Trial t;
  bool coupled = false;
  if (full_kinetics) {
    const CoupledSolve c = coupled_kinetics(f, theta0);
    out.compaction_iterations = c.iterations;
    out.heat_iterations = c.heat_iterations;
    if (c.converged) {
      coupled = true;
      cs.theta = c.theta;
      t.forces = c.forces;
      t.heat.chi = c.chi;
    } else {
      out.fallbacks = 1;
    }
  }
  if (!coupled) {
    bool failed = false;
    cs = levels.compaction == Compaction::kKinetic ? kinetic_compaction(f, theta0, failed)
                                                   : equilibrium_compaction(f, theta0, failed);
    t = trial(f, cs.theta);
    out.compaction_iterations += cs.iterations;
    out.heat_iterations += cs.heat_iterations + t.heat.iterations;
    if (failed || !usable(t.forces)) {
      out.status = UpdateStatus::kEosFailure;
      return out;
    }
  }
  // The state at n+1 is the last trial's: (rho_{n+1}, S_n, theta, chi), whose forces carry what
  // the mixture's temperature, sound speed and shear modulus need (no further EOS evaluation).
  const eos::ForcesThermo m = eos::forces_thermo(k.eos, t.forces, in.rho_new, f.c, cs.theta);
  if (!(m.status == eos::EosStatus::kOk || m.status == eos::EosStatus::kImaginarySoundSpeed)) {
    out.status = UpdateStatus::kEosFailure;
    return out;
  }
  if (!cs.converged || !t.heat.converged) {
    out.status = UpdateStatus::kNoConvergence;
    return out;
  }
  const double theta = cs.theta, chi = t.heat.chi, T = m.T;

  // 3-4. Implicit return of the solid from a* with G2 at n+1 (VERSIG, VERRLX):
  // da/dt = D'/rho - a/tau.
  Deviator5 a{};
  double dS_strength = 0.0;
  if (levels.strength) {
    const double G2 = m.G2;
    const Returned r = returned_strain(k, levels, in, G2, a_trial);
    out.strength_iterations = r.iterations;
    if (!r.converged) {
      out.status = UpdateStatus::kNoConvergence;
      return out;
    }
    a = r.a;
    Deviator5 s2{};
    for (int i = 0; i < 5; ++i) s2[i] = r.to_stress * a[i];  // s2 = 2 G2 rho2 e2 = 2 G2 rho a
    // eq. 20, phi2 term: (1-theta) s2 : (a* - a) = (1-theta) s (s* - s) / (2 G2 rho), written
    // in this sign-definite form (s <= s*) rather than as a difference of nearly equal strains.
    dS_strength = (1.0 - theta) * r.s * (r.s_trial - r.s) / (r.to_stress * T);
    Deviator5 s_mix{};
    for (int i = 0; i < 5; ++i) s_mix[i] = (1.0 - theta) * s2[i];  // eq. 7
    out.s = full(s_mix);
    out.usm = in.rho_new * m.cs2 + 4.0 / 3.0 * (1.0 - theta) * G2;
  } else {
    out.usm = in.rho_new * m.cs2;
  }

  // Entropy production of the step (eq. 20): every part is >= 0 by construction.
  // Backward Euler: the forces of the solve itself, whose signs the increments carry. The
  // instantaneous levels relax a force to zero within the step: the mean of its two ends.
  const double Pi0_step =
      levels.compaction == Compaction::kKinetic ? t.forces.Pi0 : 0.5 * (cs.Pi0_old + t.forces.Pi0);
  const double Psi_step =
      levels.heat == HeatExchange::kKinetic ? t.forces.Psi : 0.5 * (t.Psi_old + t.forces.Psi);
  out.dS_compaction = Pi0_step * (f.theta_old - theta) / T;
  out.dS_heat = Psi_step * (f.chi_old - chi) / T;
  out.dS_strength = dS_strength;
  out.entropy_production = out.dS_compaction + out.dS_heat + out.dS_strength;

  next = isv;
  next.theta = theta;
  next.chi = chi;
  for (int i = 0; i < 5; ++i) {
    next.lambda[i] = -a[i];
    next.e[i] = (1.0 - theta) * a[i];
  }
  return out;
}

/// Mixture energy e(rho, S) and its derivatives with the extra variables of `isv` (eq. 7).
eos::Potential potential(const UpdateConstants& k, double rho, double S, const CeIsv& isv) {
  return eos::mixture_potential(k.eos, rho, S, {isv.e, isv.c, isv.theta, isv.chi, isv.lambda});
}

/// The mixture deviator (1 - theta) s2 of the state `isv` at its density rho_old (eq. 7, 13).
Sym6 mixture_deviator(const UpdateConstants& k, const CeIsv& isv) {
  const double rho2 = isv.rho_old * (1.0 - isv.c) / (1.0 - isv.theta);
  const double to_stress = 2.0 * eos::solid_shear_modulus(k.eos.solid, rho2) * isv.rho_old;
  Deviator5 s{};
  for (int i = 0; i < 5; ++i)
    s[i] = (1.0 - isv.theta) * to_stress * (isv.e[i] - isv.theta * isv.lambda[i]);
  return full(s);
}

}  // namespace

CellResult update_cell(const UpdateConstants& k, const ModelLevels& levels, const CellInput& in,
                       CeIsv& isv) {
  CellResult out;
  if (!valid(in, isv)) {
    out.status = UpdateStatus::kBadInput;
    return out;
  }
  Frame f = kinetics_frame(k, levels, in, isv);
  Predicted pred;
  pred.converged = predict_strain(f, in, isv, pred.a_trial, pred.iterations);
  if (!pred.converged) {
    out.status = UpdateStatus::kNoConvergence;
    out.strength_iterations = pred.iterations;
    return out;
  }
  if (!levels.frame_entropy) {
    // FRAME = 0: one solve in the frame at S_n, none of the frame's energy condition below
    CeIsv next = isv;
    CellResult r = update_in_frame(f, pred, in, isv, next);
    r.strength_iterations += pred.iterations;
    r.entropy_iterations = 1;
    r.S_frame = isv.S_old;
    if (r.status == UpdateStatus::kOk) isv = next;
    return r;
  }
  // The frame's entropy (docs/update.md, "the entropy of the frame"): the kinetics see the
  // state at the step's end as far as the update knows the step's work. The host changes the
  // energy by the work done; the update knows it but for the viscosity: e_work(S) = e_n -
  // (p_n + p(S))/2 dV + dt (s_n + s(S)) : D / (2 rho_{n+1/2}), the host's centred work (docs/
  // host.md section 4) with p(S), s(S) of the state at n+1. The kinetics are solved at the S
  // where that state holds this energy: g(S) = e(rho_{n+1}, S, theta(S), chi(S), a) - e_work(S)
  // = 0, backward Euler for the entropy as for theta and chi. At S_n (the former frame) they
  // lag one step behind their own dissipation (compaction, exchange, plastic work), which
  // reached S only through the host's energy and its EOS call at the end of the step. g by
  // Brent from a bracket [S_n, S_n + step], the step widened by doubling (below), to
  // |g| <= sqrt(tolerance) |g(S_n)| or a bracket below tolerance
  // (|S_n| + |g(S_n)| / T); each evaluation is a full solve of steps 1-4. Where that fails (an
  // EOS range or a cap at a trial S) the frame at S_n is used and counted (`frame_fallbacks`).
  const double S_n = isv.S_old;
  const eos::Potential at_n_state = potential(k, isv.rho_old, S_n, isv);
  const double e_n = at_n_state.e, p_n = isv.rho_old * isv.rho_old * at_n_state.e_r;
  const double dV = 1.0 / in.rho_new - 1.0 / isv.rho_old;
  const double rho_half = 0.5 * (isv.rho_old + in.rho_new);
  const Sym6 s_n = mixture_deviator(k, isv);
  auto contract_D = [&](const Sym6& s) {
    return s[0] * in.D[0] + s[1] * in.D[1] + s[2] * in.D[2] +
           2.0 * (s[3] * in.D[3] + s[4] * in.D[4] + s[5] * in.D[5]);
  };
  const double work_n = contract_D(s_n);
  int passes = 0;
  CeIsv next = isv, next_n = isv;
  CellResult last, at_n;
  double last_S = S_n, T_last = 0.0;
  bool failed = false;
  auto solve_at = [&](double S) {
    ++passes;
    f.S = S;
    last = update_in_frame(f, pred, in, isv, next);
    last_S = S;
    out.compaction_iterations += last.compaction_iterations;
    out.heat_iterations += last.heat_iterations;
    out.strength_iterations += last.strength_iterations;
    out.fallbacks += last.fallbacks;
    if (last.status != UpdateStatus::kOk) failed = true;
    if (failed) return 0.0;
    const eos::Potential e = potential(k, in.rho_new, S, next);
    T_last = e.e_S;
    const double p = in.rho_new * in.rho_new * e.e_r;
    const double e_work =
        e_n - 0.5 * (p_n + p) * dV + 0.5 * in.dt * (work_n + contract_D(last.s)) / rho_half;
    const double g = e.e - e_work;
    if (!std::isfinite(g)) failed = true;
    return g;
  };
  auto finish = [&](const CellResult& r, const CeIsv& state, double S, int frame_fallback) {
    const CellResult counts = out;
    out = r;
    out.compaction_iterations = counts.compaction_iterations;
    out.heat_iterations = counts.heat_iterations;
    out.strength_iterations = counts.strength_iterations + pred.iterations;
    out.fallbacks = counts.fallbacks;
    out.entropy_iterations = passes;
    out.frame_fallbacks = frame_fallback;
    out.S_frame = S;
    if (out.status == UpdateStatus::kOk) isv = state;
    return out;
  };
  const double g_n = solve_at(S_n);
  if (failed) return finish(last, next, S_n, 0);
  at_n = last;
  next_n = next;
  auto former = [&]() { return finish(at_n, next_n, S_n, 1); };
  const double T_n = T_last;
  if (!(T_n > 0.0)) return former();
  const double x_tol = levels.solver.tolerance * (std::abs(S_n) + std::abs(g_n) / T_n);
  const double f_tol = std::sqrt(levels.solver.tolerance) * std::abs(g_n);
  if (!(std::abs(g_n) > T_n * x_tol)) return finish(at_n, next_n, S_n, 0);
  // The bracket: the first trial S_n + the production at S_n where the relaxation released
  // energy (g < 0; e is convex in S, steeply so through the gas's share, so the Newton step
  // overshoots the root by orders of magnitude), else the Newton step. While a trial stays on
  // S_n's side of the root the next is the secant through the last two (beyond the root where g
  // is convex; at least twice as far from S_n as the last). A trial that fails (an EOS range or a
  // cap: a trial entropy whose gas share overflows at chi_n) bounds the search: the next lies
  // halfway to it (at most kMaxTrialFailures such failures).
  const double dS_n = at_n.entropy_production;
  const double step = g_n < 0.0 && dS_n > 0.0 ? std::min(dS_n, -g_n / T_n) : -g_n / T_n;
  const double dir = step > 0.0 ? 1.0 : -1.0;
  double S_a = S_n, g_a = g_n;  // the last trial on S_n's side of the root
  double S_b = S_n + step, g_b = g_n, far = std::numeric_limits<double>::infinity();
  int trial_failures = 0;
  bool bracketed = false;
  for (int i = 0; i < kMaxBracketSteps && trial_failures <= kMaxTrialFailures; ++i) {
    g_b = solve_at(S_b);
    if (failed) {
      failed = false;
      ++trial_failures;
      far = dir * (S_b - S_n);
      S_b = 0.5 * (S_a + S_b);
      continue;
    }
    if (g_b * g_n <= 0.0) {
      bracketed = true;
      break;
    }
    const double secant = S_b - g_b * (S_b - S_a) / (g_b - g_a);
    S_a = S_b;
    g_a = g_b;
    double t = std::isfinite(secant) ? dir * (secant - S_n) : 0.0;
    t = std::max(t, 2.0 * dir * (S_a - S_n));
    if (!(t < far)) t = 0.5 * (dir * (S_a - S_n) + far);
    S_b = S_n + dir * t;
  }
  if (!bracketed) return former();
  const RootResult root =
      brent(solve_at, S_a, S_b, g_a, g_b, x_tol, f_tol, levels.solver.max_iterations);
  // a bracket closed on a jump of g is no root: where theta(S) has a fold (the root next to
  // theta_n vanishes as S rises, theta jumps), g is discontinuous
  if (failed || !root.converged || !(std::abs(root.f) <= kMaxJumpShare * std::abs(g_n)))
    return former();
  if (last_S != root.x) {
    solve_at(root.x);
    if (failed) return former();
  }
  return finish(last, next, root.x, 0);
}

}  // namespace ver
