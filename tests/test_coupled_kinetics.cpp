// The coupled Newton of the full model's kinetics (ep_module/coupled_kinetics.hpp): its
// Jacobian against central differences of its residual, and its root against the nested solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ep_module/coupled_kinetics.hpp"
#include "ep_module/update.hpp"

namespace ver {
namespace {

struct Cell {
  CellInput in;
  CeIsv isv;
};

/// Shocked sand cells as in bench_update: theta from 0.85 down to 0.01, gas up to 1e6 K,
/// compressive steps of up to 5 % over dt = 10 ns.
std::vector<Cell> shocked_cells(const Material& m, int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Cell> out;
  for (int i = 0; i < n; ++i) {
    Cell c;
    c.isv.c = m.dc.c_init;
    c.isv.theta = std::exp(std::log(0.01) + u(gen) * std::log(m.dc.theta_init / 0.01));
    c.isv.rho_old = m.input[Key::RHO] * (1.0 - m.dc.theta_init) / (1.0 - c.isv.theta);
    const double S1 = 8.0 * m.dc.cvg * u(gen), S2 = m.input[Key::CVS] * u(gen);
    c.isv.S_old = c.isv.c * S1 + (1.0 - c.isv.c) * S2;
    c.isv.chi = c.isv.c * S1 - (1.0 - c.isv.c) * S2;
    const double lambda = 2e-3 * (u(gen) - 0.5);
    c.isv.lambda = {lambda, -0.5 * lambda, 0.0, 0.0, 0.0};
    for (int j = 0; j < 5; ++j) c.isv.e[j] = -(1.0 - c.isv.theta) * c.isv.lambda[j];
    c.in.dt = std::pow(10.0, -5.0 + 3.0 * u(gen));
    c.in.rho_new = c.isv.rho_old * (1.0 + 0.05 * u(gen));
    c.in.D = {-std::log(c.in.rho_new / c.isv.rho_old) / c.in.dt, 0, 0, 0, 0, 0};
    c.in.p_old = 3.0 * u(gen);
    out.push_back(c);
  }
  return out;
}

Material sand() {
  MaterialResult r = load_material(VER_DATA_DIR "/VP_data", "SAND");
  EXPECT_TRUE(r.material.has_value()) << format_all(r.errors);
  return *r.material;
}

TEST(CoupledKinetics, JacobianMatchesCentralDifferences) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  const ModelLevels levels;
  int checked = 0, compacting = 0;
  for (const Cell& c : shocked_cells(m, 200, 7)) {
    Frame f{k, levels, c.in.rho_new, c.isv.S_old, c.in.dt, c.isv.theta, c.isv.chi, {}, c.isv.c};
    for (int i = 0; i < 5; ++i) f.a[i] = c.isv.e[i] - c.isv.theta * c.isv.lambda[i];
    const double theta0 = theta0_of_pressure(k.compaction, c.in.p_old);
    // a point away from the start, and away from the kink of psi0 at theta0
    const double theta = 0.97 * c.isv.theta;
    if (std::abs(theta - theta0) < 1e-3 * theta) continue;
    const KineticResidual x0 = kinetic_residual(f, theta0, theta, 0.0);
    ASSERT_TRUE(x0.valid);
    const double r = 0.5 * x0.r_n;
    const KineticResidual x = kinetic_residual(f, theta0, theta, r);
    ASSERT_TRUE(x.valid);
    const double h[2] = {1e-6 * std::min(theta, 1.0 - theta), 1e-6 * std::max(1.0, std::abs(r))};
    for (int j = 0; j < 2; ++j) {
      const KineticResidual p =
          kinetic_residual(f, theta0, theta + (j == 0 ? h[0] : 0.0), r + (j == 1 ? h[1] : 0.0));
      const KineticResidual q =
          kinetic_residual(f, theta0, theta - (j == 0 ? h[0] : 0.0), r - (j == 1 ? h[1] : 0.0));
      ASSERT_TRUE(p.valid && q.valid);
      for (int i = 0; i < 2; ++i) {
        // F1 = theta - theta_n + dt Pi0 psi0 and F2 = r - r_n + beta sinh r: the identity parts
        // (dtheta/dtheta = 1, dr/dr = 1) are exact on both sides and taken out, so the physics
        // terms (dt Pi0 psi0, r_n(theta), beta sinh r) are checked at their own scale
        const double identity = i == j ? 1.0 : 0.0;
        const double fd = (p.F[i] - q.F[i]) / (2.0 * h[j]) - identity;
        const double an = x.J[2 * i + j] - identity;
        const double scale = std::max(std::abs(x.J[2 * i] - (i == 0 ? 1.0 : 0.0)),
                                      std::abs(x.J[2 * i + 1] - (i == 1 ? 1.0 : 0.0)));
        // 1e-5 of that scale, plus the rounding of a central difference of an O(theta) residual
        const double rounding = 1e-15 * std::max(1.0, std::abs(theta) + std::abs(r)) / h[j];
        EXPECT_NEAR(an, fd, 1e-5 * scale + rounding)
            << "dF" << i + 1 << "/d" << (j == 0 ? "theta" : "r") << " at theta " << theta << " r "
            << r << " dt " << c.in.dt;
      }
    }
    ++checked;
    if (theta > theta0) ++compacting;  // psi0 > 0: the compaction row's physics is tested
  }
  EXPECT_GT(checked, 150);
  EXPECT_GT(compacting, 50);
}

/// r on F2 = 0 at theta by bisection on the residual itself (F2 rises in r; its root lies between
/// 0 and r_n): a reference that shares no code with the solver's scalar Newton.
double r_on_curve(const Frame& f, double theta0, double theta) {
  const KineticResidual at0 = kinetic_residual(f, theta0, theta, 0.0);
  double lo = std::min(0.0, at0.r_n), hi = std::max(0.0, at0.r_n);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (kinetic_residual(f, theta0, theta, mid).F[1] > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

/// G(theta) = F1 on F2 = 0.
double g_of(const Frame& f, double theta0, double theta) {
  return kinetic_residual(f, theta0, theta, r_on_curve(f, theta0, theta)).F[0];
}

TEST(CoupledKinetics, SignOfGFromAPointOffTheCurve) {
  // sign_of_g tells the sign of G(theta) = F1 on F2 = 0 from a point (theta, r) off that curve;
  // the coupled Newton's bracket narrows by it: wherever it answers, it must be G's sign. Points
  // on both sides of a root of G (where F1 off the curve can have the other sign) and away from it
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  const ModelLevels levels;
  int answered = 0, abstained = 0, near_root = 0, roots = 0;
  for (const Cell& c : shocked_cells(m, 100, 13)) {
    Frame f{k, levels, c.in.rho_new, c.isv.S_old, c.in.dt, c.isv.theta, c.isv.chi, {}, c.isv.c};
    for (int i = 0; i < 5; ++i) f.a[i] = c.isv.e[i] - c.isv.theta * c.isv.lambda[i];
    const double theta0 = theta0_of_pressure(k.compaction, c.in.p_old);
    if (!(c.isv.theta > theta0)) continue;
    // a root of G by bisection in the nested solve's bracket
    const double g_n = g_of(f, theta0, c.isv.theta);
    double lo = g_n > 0.0 ? std::max(theta0, 0.0) : c.isv.theta;
    double hi = g_n > 0.0 ? c.isv.theta : 1.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (g_of(f, theta0, mid) > 0.0 ? hi : lo) = mid;
    }
    const double root = 0.5 * (lo + hi);
    if (!(root > theta0 && root < 1.0 - 1e-6)) continue;
    ++roots;
    for (const double offset : {-0.3, -1e-4, -1e-7, -1e-10, 1e-10, 1e-7, 1e-4, 0.3}) {
      const double theta = root * (1.0 + offset);
      if (!(theta > theta0 && theta < 1.0)) continue;
      const double r_star = r_on_curve(f, theta0, theta);
      const KineticResidual on = kinetic_residual(f, theta0, theta, r_star);
      ASSERT_TRUE(on.valid);
      const int g_sign = on.F[0] > 0.0 ? 1 : (on.F[0] < 0.0 ? -1 : 0);
      for (const double dr : {-0.4, -1e-2, -1e-5, 1e-5, 1e-2, 0.4}) {
        const KineticResidual x = kinetic_residual(f, theta0, theta, r_star + dr);
        ASSERT_TRUE(x.valid);
        const int s = sign_of_g(x.F, x.J);
        if (s == 0) {
          ++abstained;
          continue;
        }
        ++answered;
        near_root += std::abs(offset) < 1e-6;
        EXPECT_EQ(s, g_sign) << "theta " << theta << " r* " << r_star << " dr " << dr << " F1 "
                             << x.F[0] << " G " << on.F[0];
      }
    }
  }
  // measured: 54 roots, 1123 answers (340 of them within 1e-7 of a root), 1247 abstentions
  EXPECT_GT(roots, 40);
  EXPECT_GT(answered, 800);   // the bracket narrows without a scalar solve at most points
  EXPECT_GT(abstained, 800);  // next to a root F1 is within the reach of the r error
  EXPECT_GT(near_root, 200);  // and answers from right next to a root, where it matters
}

/// |F1| / min(theta, 1 - theta) and |F2| / max(1, |r|) of the kinetic residual at the
/// update's (theta, chi) at n+1: r from chi by the residual's own linear map chi(r).
double residual_at(const Material& m, const Cell& c, double theta, double chi, double S) {
  const UpdateConstants k = update_constants(m);
  const ModelLevels levels;
  Frame f = kinetics_frame(k, levels, c.in, c.isv);
  f.S = S;  // the frame's entropy (docs/update.md)
  eos::Deviator5 a_trial;
  int iterations = 0;
  if (!predict_strain(f, c.in, c.isv, a_trial, iterations)) return INFINITY;
  const double theta0 = theta0_of_pressure(k.compaction, c.in.p_old);
  const KineticResidual at0 = kinetic_residual(f, theta0, theta, 0.0);
  const KineticResidual at1 = kinetic_residual(f, theta0, theta, 1.0);
  if (!at0.valid || !at1.valid) return INFINITY;
  const double r = (chi - at0.chi) / (at1.chi - at0.chi);
  const KineticResidual x = kinetic_residual(f, theta0, theta, r);
  if (!x.valid) return INFINITY;
  return std::max(std::abs(x.F[0]) / std::min(theta, 1.0 - theta),
                  std::abs(x.F[1]) / std::max(1.0, std::abs(r)));
}

TEST(CoupledKinetics, SameRootAsTheNestedSolve) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ModelLevels coupled, nested;
  nested.coupled = false;
  coupled.frame_entropy = nested.frame_entropy = false;  // both kinetic solves in one frame
  int fallbacks = 0, moved = 0, other_root = 0;
  for (const Cell& c : shocked_cells(m, 4000, 11)) {
    CeIsv a = c.isv, b = c.isv;
    const CellResult ra = update_cell(k, coupled, c.in, a);
    const CellResult rb = update_cell(k, nested, c.in, b);
    ASSERT_EQ(ra.status, UpdateStatus::kOk) << describe(ra.status);
    ASSERT_EQ(rb.status, UpdateStatus::kOk) << describe(rb.status);
    EXPECT_EQ(rb.fallbacks, 0);
    fallbacks += ra.fallbacks;
    moved += std::abs(c.isv.theta - a.theta) > 1e-6 * c.isv.theta;
    if (std::abs(a.theta - b.theta) > 1e-9 * c.isv.theta) {
      // G(theta) has several roots in the nested solve's bracket (a gas far hotter than the
      // solid pushing the pores open by tens of per cent in one long step): Brent may take any
      // of them, the coupled Newton from theta_n takes the one next to theta_n.
      EXPECT_LT(std::abs(a.theta - c.isv.theta), std::abs(b.theta - c.isv.theta));
      EXPECT_GT(c.in.dt, 1e-4) << "theta_n " << c.isv.theta;
      // and both are roots of the backward-Euler equations, not a solver's stray stop
      EXPECT_LT(residual_at(m, c, a.theta, a.chi, ra.S_frame), 1e-9)
          << "coupled, theta " << a.theta;
      EXPECT_LT(residual_at(m, c, b.theta, b.chi, rb.S_frame), 1e-9) << "nested, theta " << b.theta;
      ++other_root;
      continue;
    }
    // both within the solver tolerance (1e-13 min(theta, 1-theta)) of one root
    EXPECT_NEAR(a.theta, b.theta, 1e-12 * c.isv.theta);
    EXPECT_LT(residual_at(m, c, a.theta, a.chi, ra.S_frame), 1e-9) << "theta " << a.theta;
    const double chi_scale = std::abs(c.isv.chi) + std::abs(c.isv.S_old);
    EXPECT_NEAR(a.chi, b.chi, 1e-11 * chi_scale);
    EXPECT_NEAR(ra.entropy_production, rb.entropy_production,
                1e-9 * std::abs(rb.entropy_production) + 1e-15 * chi_scale);
    EXPECT_NEAR(ra.s[0], rb.s[0], 1e-10 * std::abs(rb.s[0]) + 1e-14);
  }
  EXPECT_EQ(fallbacks, 0);
  EXPECT_LT(other_root, 40);  // 1 % of the cells
  EXPECT_GT(moved, 2000);     // half the cells compact or open by 1e-6 or more: 2128 measured
}

TEST(CoupledKinetics, FewIterationsFromTheStateAtN) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ModelLevels levels;
  levels.frame_entropy = false;  // one kinetic solve per update, in the frame at S_n
  int total = 0, worst = 0, n = 0;
  for (Cell c : shocked_cells(m, 2000, 5)) {
    c.in.dt = 1e-4;  // a host's shocked-cell step, 1 ns
    c.in.D = {-std::log(c.in.rho_new / c.isv.rho_old) / c.in.dt, 0, 0, 0, 0, 0};
    const CellResult r = update_cell(k, levels, c.in, c.isv);
    ASSERT_EQ(r.status, UpdateStatus::kOk);
    EXPECT_EQ(r.fallbacks, 0);
    total += r.compaction_iterations;
    worst = std::max(worst, r.compaction_iterations);
    ++n;
  }
  EXPECT_LT(static_cast<double>(total) / n, 3.0);  // quadratic convergence: 2.2 measured
  EXPECT_LE(worst, 8);
}

// The frame's entropy (FRAME = 1, docs/update.md) in the shocked cells of bench_update (dt = 10
// ns): the state at n+1 holds the energy of the host's centred work, g(S*) = e(rho_{n+1}, S*,
// state at n+1) - e_n + (p_n + p) dV / 2 - dt (s_n + s) : D / (2 rho_{n+1/2}) within sqrt(NTOL)
// of g(S_n), and the bracket search reaches it where a trial entropy fails (a gas share
// overflowing the EOS at chi_n): the frame at S_n in 8 of these 1000 cells (410 with the former
// doubling search, which gave up at the first failed trial; one of the 8 is a fold of theta(S),
// where theta jumps from 0.078 to 0.962 as S rises by 0.6 %: g has no root there).
// e and p are defined where the frozen sound speed is imaginary (a cell in tension)
bool usable(eos::EosStatus s) {
  return s == eos::EosStatus::kOk || s == eos::EosStatus::kImaginarySoundSpeed;
}

TEST(CoupledKinetics, TheFrameEntropyHoldsTheEnergyOfTheWork) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ModelLevels levels;
  levels.frame_entropy = true;
  int n = 0, former = 0;
  for (Cell c : shocked_cells(m, 1000, 17)) {
    c.in.dt = 1e-3;
    c.in.D = {-std::log(c.in.rho_new / c.isv.rho_old) / c.in.dt, 0, 0, 0, 0, 0};
    const CeIsv at_n = c.isv;
    const eos::MixtureIsv isv_n{at_n.e, at_n.c, at_n.theta, at_n.chi, at_n.lambda};
    const eos::MixturePoint s_n = eos::evaluate(k.eos, at_n.rho_old, at_n.S_old, isv_n);
    ASSERT_TRUE(usable(s_n.status));
    const CellResult r = update_cell(k, levels, c.in, c.isv);
    ASSERT_EQ(r.status, UpdateStatus::kOk) << describe(r.status);
    ++n;
    if (r.frame_fallbacks > 0) {
      EXPECT_EQ(r.S_frame, at_n.S_old);
      ++former;
      continue;
    }
    const eos::MixtureIsv isv{c.isv.e, c.isv.c, c.isv.theta, c.isv.chi, c.isv.lambda};
    const double dV = 1.0 / c.in.rho_new - 1.0 / at_n.rho_old;
    const double rho_half = 0.5 * (at_n.rho_old + c.in.rho_new);
    const double work_n = (1.0 - at_n.theta) * s_n.s2[0] * c.in.D[0];
    auto g = [&](double S) {
      const eos::MixturePoint e = eos::evaluate(k.eos, c.in.rho_new, S, isv);
      EXPECT_TRUE(usable(e.status));
      return e.e - s_n.e + 0.5 * (s_n.mix.p + e.mix.p) * dV -
             0.5 * c.in.dt * (work_n + r.s[0] * c.in.D[0]) / rho_half;
    };
    const double g_n = g(at_n.S_old);  // the state at n+1 at S_n: what the relaxation released
    EXPECT_LE(std::abs(g(r.S_frame)), 1e-6 * std::abs(g_n) + 1e-12 * std::abs(s_n.e))
        << "theta_n " << at_n.theta << " S_n " << at_n.S_old;
  }
  EXPECT_LT(former, n / 50);  // 8 of 1000 measured
}

}  // namespace
}  // namespace ver
