// The Lagrangian constitutive update of one cell (docs/model.md section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/units.hpp"
#include "eos_module/phases.hpp"
#include "ep_module/update.hpp"

namespace ver {
namespace {

Material sand() {
  MaterialResult r = load_material(VER_DATA_DIR "/VP_data", "SAND");
  EXPECT_TRUE(r.material.has_value()) << format_all(r.errors);
  return *r.material;
}

CeIsv initial(const Material& m) {
  CeIsv isv;
  isv.c = m.dc.c_init;
  isv.theta = m.dc.theta_init;
  isv.rho_old = m.input[Key::RHO];
  return isv;
}

/// Uniaxial strain along x from rho_old to rho_new over dt.
CellInput uniaxial(double rho_old, double rho_new, double dt, double p_old) {
  CellInput in;
  in.D = {-std::log(rho_new / rho_old) / dt, 0, 0, 0, 0, 0};
  in.dt = dt;
  in.rho_new = rho_new;
  in.p_old = p_old;
  return in;
}

eos::MixtureIsv eos_isv(const CeIsv& c) {
  return {c.e, c.c, c.theta, c.chi, c.lambda};
}

TEST(Update, ElasticLimitGivesTwoGTimesTheDeviatoricStrain) {
  const Material m = sand();
  UpdateConstants k = update_constants(m);
  k.strength.compression.tau0 *= 1e9;  // nearly elastic
  k.compaction.psi00 = 0.0;            // keep theta fixed
  ModelLevels levels;
  levels.heat = HeatExchange::kAdiabatic;
  CeIsv isv = initial(m);
  const double rho0 = isv.rho_old, rho1 = rho0 * 1.0001, dt = 1e-4;
  const CellInput in = uniaxial(rho0, rho1, dt, m.gc.p0);
  const CellResult r = update_cell(k, levels, in, isv);
  ASSERT_EQ(r.status, UpdateStatus::kOk) << describe(r.status);
  EXPECT_EQ(isv.theta, m.dc.theta_init);
  const double rho2 = rho1 * (1 - isv.c) / (1 - isv.theta);
  const double G2 = eos::solid_shear_modulus(k.eos.solid, rho2);
  // deviatoric strain increment of the step: dt D' with D' = D - tr(D)/3; s = (1-theta) 2 G2
  // rho_new dt D' / rho_half (the solid carries the deviator, eq. 7, 13)
  const double Dxx = in.D[0], factor = rho1 / (0.5 * (rho0 + rho1));
  EXPECT_NEAR(r.s[0], (1 - isv.theta) * 2 * G2 * factor * dt * (2.0 / 3.0) * Dxx,
              1e-8 * std::abs(r.s[0]));
  EXPECT_NEAR(r.s[1], (1 - isv.theta) * 2 * G2 * factor * dt * (-1.0 / 3.0) * Dxx,
              1e-8 * std::abs(r.s[1]));
  EXPECT_DOUBLE_EQ(r.s[2], r.s[1]);
  EXPECT_NEAR(r.dS_strength, 0.0, 1e-12 * std::abs(r.s[0]));
}

TEST(Update, BackwardEulerResidualsVanish) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ModelLevels levels;
  CeIsv isv = initial(m);
  const double dt = 1e-2;  // 0.1 us
  const CellInput in = uniaxial(isv.rho_old, 0.6, dt, 0.05);
  const CeIsv before = isv;
  const CellResult r = update_cell(k, levels, in, isv);
  ASSERT_EQ(r.status, UpdateStatus::kOk) << describe(r.status);
  EXPECT_LT(isv.theta, before.theta);  // compacted
  // Re-evaluate the state in which theta and chi were solved: (rho_new, S_n), the returned theta
  // and chi, and the solid's strain predicted at n+1: the elastic trial a* = a_n + dt D'/rho_half
  // (a_n = 0 here) returned with G2 at (rho_new, theta_n).
  const double rho_half = 0.5 * (before.rho_old + in.rho_new);
  const double a_trial = dt * (2.0 / 3.0) * in.D[0] / rho_half;  // the 11 part; 22 = 33 = -11/2
  const double G2_n =
      eos::solid_shear_modulus(k.eos.solid, in.rho_new * (1 - before.c) / (1 - before.theta));
  const double to_stress = 2 * G2_n * in.rho_new;
  const double s_trial = to_stress * std::abs(a_trial) * std::sqrt(1.5);  // |(1, -1/2, -1/2)|
  const ReturnSolve ret =
      stress_return(k.strength.compression, k.strength.N0, k.strength.M, G2_n, s_trial, dt,
                    levels.solver.tolerance, levels.solver.max_iterations);
  ASSERT_TRUE(ret.converged);
  const double a11 = a_trial * ret.x / s_trial;
  ASSERT_LT(ret.x, 0.5 * s_trial);  // plastic: the frame's strain is not the trial's
  eos::MixtureIsv e = eos_isv(isv);
  e.e = {(1 - isv.theta) * a11, (1 - isv.theta) * -0.5 * a11, 0, 0, 0};
  e.lambda = {-a11, 0.5 * a11, 0, 0, 0};
  const eos::MixturePoint s = eos::evaluate(k.eos, in.rho_new, before.S_old, e);
  const double theta0 = theta0_of_pressure(k.compaction, in.p_old);
  const double psi = s.Pi0 * psi0(k.compaction, isv.theta, theta0);
  EXPECT_NEAR(isv.theta - before.theta + dt * psi, 0.0, 1e-12);  // eq. 4
  const double h = heat_transfer_coefficient(k.heat, isv.theta);
  const double T1 = s.gas.T, T2 = s.solid.T;
  const double omega = s.Psi * 2 * (h / in.rho_new) * (T1 + T2) / (T1 * T2);  // eq. 18
  EXPECT_NEAR(isv.chi - before.chi + dt * omega, 0.0,
              1e-10 * std::abs(dt * omega) + 1e-18);  // eq. 5
  EXPECT_GE(r.dS_compaction, 0.0);
  EXPECT_GE(r.dS_heat, 0.0);
  EXPECT_GE(r.dS_strength, 0.0);
}

TEST(Update, HeatExchangeLevels) {
  const Material m = sand();
  UpdateConstants k = update_constants(m);
  k.compaction.psi00 = 0.0;  // theta fixed: the phase temperatures move by chi alone
  for (HeatExchange level :
       {HeatExchange::kKinetic, HeatExchange::kAdiabatic, HeatExchange::kEquilibrium}) {
    ModelLevels levels;
    levels.heat = level;
    CeIsv isv = initial(m);
    isv.S_old = 6.0 * isv.c * k.eos.gas.cv;  // with chi = S all of it in the gas: T1 = e^6 T0
    isv.chi = isv.S_old;
    const eos::MixturePoint s0 = eos::evaluate(k.eos, isv.rho_old, isv.S_old, eos_isv(isv));
    const double r0 = std::log(s0.gas.T / s0.solid.T);
    ASSERT_NEAR(r0, 6.0, 1e-12);
    const double chi_before = isv.chi;
    // At rest, 20 steps of 10 us: the exchange time of the 0.1 mm grains is much shorter.
    CellResult r;
    for (int step = 0; step < 20; ++step) {
      r = update_cell(k, levels, uniaxial(isv.rho_old, isv.rho_old, 1.0, 0.0), isv);
      ASSERT_EQ(r.status, UpdateStatus::kOk);
    }
    const eos::MixturePoint s = eos::evaluate(k.eos, isv.rho_old, isv.S_old, eos_isv(isv));
    const double ratio = s.gas.T / s.solid.T;
    if (level == HeatExchange::kAdiabatic) {
      EXPECT_EQ(isv.chi, chi_before);
      EXPECT_EQ(r.dS_heat, 0.0);
      EXPECT_NEAR(std::log(ratio), r0, 1e-12);
    } else {
      EXPECT_NEAR(ratio, 1.0, level == HeatExchange::kEquilibrium ? 1e-12 : 1e-9)
          << static_cast<int>(level);
      EXPECT_LT(isv.chi, chi_before);  // entropy moved from the gas to the solid
    }
  }
}

TEST(Update, KineticHeatExchangeStepIsBetweenTheLimits) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  CeIsv start = initial(m);
  start.S_old = 6.0 * start.c * k.eos.gas.cv;
  start.chi = start.S_old;
  for (double dt : {1e-6, 1e-3, 1.0, 1e3}) {
    CeIsv isv = start;
    const CellResult r = update_cell(k, ModelLevels{}, uniaxial(0.4, 0.4, dt, 0.0), isv);
    ASSERT_EQ(r.status, UpdateStatus::kOk);
    const eos::MixturePoint s = eos::evaluate(k.eos, 0.4, isv.S_old, eos_isv(isv));
    const double ratio = std::log(s.gas.T / s.solid.T);
    EXPECT_GT(ratio, 0.0) << dt;
    EXPECT_LT(ratio, 6.0) << dt;
    EXPECT_GT(r.dS_heat, 0.0) << dt;
  }
}

// The frame's entropy (docs/update.md): the kinetics are solved at the S where the state at n+1
// holds the energy of the host's work. A cell at rest with a hot gas and open pores: no work,
// so that state keeps the energy of n, and the host's EOS call at that energy returns the
// frame's entropy; its rise is the step's own production (eq. 20), to first order in dt.
// FRAME = 1 (ModelLevels::frame_entropy); the default FRAME = 0 solves at S_n.
TEST(Update, TheFrameEntropyKeepsTheEnergyOfAStepWithoutWork) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ModelLevels frame;
  frame.frame_entropy = true;
  CeIsv start = initial(m);
  start.S_old = 4.0 * start.c * k.eos.gas.cv;
  start.chi = start.S_old;
  const double e_n = eos::evaluate(k.eos, 0.4, start.S_old, eos_isv(start)).e;
  double last_gap = 1.0;
  for (double dt : {1e-2, 1e-3, 1e-4}) {
    CeIsv isv = start;
    const CellResult r = update_cell(k, frame, uniaxial(0.4, 0.4, dt, 0.0), isv);
    ASSERT_EQ(r.status, UpdateStatus::kOk);
    EXPECT_EQ(r.frame_fallbacks, 0);
    EXPECT_GT(r.entropy_iterations, 2) << dt;
    const double rise = r.S_frame - start.S_old;
    EXPECT_GT(rise, 0.0) << dt;
    // g = e - e_n to sqrt(tol) = 3e-7 of g(S_n), the energy the relaxation released at S_n
    const double g_n = eos::evaluate(k.eos, 0.4, start.S_old, eos_isv(isv)).e - e_n;
    EXPECT_LT(g_n, 0.0) << dt;
    const double e = eos::evaluate(k.eos, 0.4, r.S_frame, eos_isv(isv)).e;
    EXPECT_NEAR(e, e_n, 1e-6 * std::abs(g_n) + 1e-13 * std::abs(e_n)) << dt;
    const eos::MixturePoint host = eos::energy_form(k.eos, 0.4, e_n, eos_isv(isv));
    ASSERT_EQ(host.status, eos::EosStatus::kOk);
    EXPECT_NEAR(host.S, r.S_frame, 1e-5 * rise) << dt;
    // rise against production: 3.4e-3, 3.4e-4, 5.4e-5 of the rise measured (first order)
    const double gap = std::abs(rise - r.entropy_production) / rise;
    EXPECT_LT(gap, 0.3 * last_gap) << dt;
    last_gap = gap;
  }
  EXPECT_LT(last_gap, 1e-4);
}

// The default (FRAME = 0) solves the kinetics at S_n, the former frame (docs/update.md).
TEST(Update, TheDefaultFrameIsTheEntropyAtN) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ASSERT_FALSE(ModelLevels{}.frame_entropy);
  CeIsv start = initial(m);
  start.S_old = 4.0 * start.c * k.eos.gas.cv;
  start.chi = start.S_old;
  CeIsv isv = start;
  const CellResult r = update_cell(k, ModelLevels{}, uniaxial(0.4, 0.4, 1e-3, 0.0), isv);
  ASSERT_EQ(r.status, UpdateStatus::kOk);
  EXPECT_EQ(r.S_frame, start.S_old);
  EXPECT_EQ(r.frame_fallbacks, 0);
}

TEST(Update, EquilibriumCompactionBalancesPi0) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  ModelLevels levels;
  levels.compaction = Compaction::kEquilibrium;
  levels.heat = HeatExchange::kAdiabatic;
  levels.strength = false;  // Pi0 is balanced with the strains at n
  CeIsv isv = initial(m);
  const CellInput in = uniaxial(isv.rho_old, 0.5, 1e-3, 0.0);
  const CellResult r = update_cell(k, levels, in, isv);
  ASSERT_EQ(r.status, UpdateStatus::kOk);
  const eos::MixturePoint s = eos::evaluate(k.eos, in.rho_new, isv.S_old, eos_isv(isv));
  EXPECT_NEAR(s.Pi0 * in.rho_new, 0.0, 1e-10 * s.solid.p + 1e-13);
  EXPECT_GT(isv.theta, theta0_of_pressure(k.compaction, 0.0));
}

TEST(Update, StressReturnSatisfiesTheImplicitEquation) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  const double G = m.dc.G;
  for (double s_trial : {1e-6, 0.1, 0.5, 2.0, 20.0}) {
    for (double dt : {1e-8, 1e-3, 1.0, 1e5}) {
      const ReturnSolve r = stress_return(k.strength.compression, k.strength.N0, k.strength.M, G,
                                          s_trial, dt, 1e-14, 100);
      ASSERT_TRUE(r.converged) << s_trial << " " << dt;
      const double dt_tau = std::exp(
          log_dt_over_tau(k.strength.compression, k.strength.N0, k.strength.M, G, r.x, dt));
      EXPECT_NEAR(r.x * (1 + dt_tau), s_trial, 1e-12 * s_trial) << s_trial << " " << dt;
      EXPECT_LE(r.x, s_trial);
      EXPECT_GT(r.x, 0.0);
    }
  }
}

TEST(Update, TemperatureRatioRootFromAnyStart) {
  // r + beta sinh(r) = r_n from the bound (cold) and from guesses on both sides of the root,
  // outside the bracket and of the wrong sign: the same root, never more than one extra step.
  for (double r_n : {-20.0, -1.0, -1e-6, 1e-6, 0.3, 5.0, 40.0}) {
    for (double beta : {1e-8, 1e-2, 1.0, 1e3, 1e9}) {
      const RatioSolve cold = solve_temperature_ratio(r_n, beta, 1e-14, 100);
      ASSERT_TRUE(cold.converged) << r_n << " " << beta;
      const double slope = 1.0 + beta * std::cosh(cold.x);  // the residual of an error dr
      EXPECT_NEAR(cold.x + beta * std::sinh(cold.x), r_n, 1e-14 * slope + 1e-15 * std::abs(r_n));
      for (double f : {-1.0, 0.0, 0.01, 0.5, 0.999, 1.001, 2.0, 1e3}) {
        const RatioSolve warm = solve_temperature_ratio(r_n, beta, 1e-14, 100, f * cold.x);
        ASSERT_TRUE(warm.converged) << r_n << " " << beta << " " << f;
        EXPECT_NEAR(warm.x, cold.x, 1e-13 * std::max(1.0, std::abs(cold.x)))
            << r_n << " " << beta << " " << f;
        EXPECT_LE(warm.iterations, cold.iterations + 1) << r_n << " " << beta << " " << f;
      }
    }
  }
}

TEST(Update, SecondLawAndBoundsOnRandomSteps) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int strength = 0; strength < 2; ++strength) {
    ModelLevels levels;
    levels.strength = strength == 1;
    for (int i = 0; i < 300; ++i) {
      CeIsv isv = initial(m);
      isv.theta = 0.02 + 0.95 * u(gen);
      isv.S_old = 1e-3 * u(gen);
      isv.chi = 1e-4 * (u(gen) - 0.5);
      isv.rho_old = isv.c * 0 + 0.4 * (1 + 3 * u(gen));
      const double lambda = 1e-3 * (u(gen) - 0.5);
      isv.lambda = {lambda, -0.5 * lambda, 0.1 * lambda, 0, 0};
      for (int j = 0; j < 5; ++j) isv.e[j] = -(1 - isv.theta) * isv.lambda[j];
      const double rho_new = isv.rho_old * std::exp(0.2 * (u(gen) - 0.3));
      const double dt = std::pow(10.0, -6 + 8 * u(gen));
      const CellInput in = uniaxial(isv.rho_old, rho_new, dt, 2.0 * (u(gen) - 0.2));
      const CeIsv before = isv;
      const CellResult r = update_cell(k, levels, in, isv);
      if (r.status != UpdateStatus::kOk) {
        EXPECT_EQ(r.status, UpdateStatus::kEosFailure) << describe(r.status);
        EXPECT_EQ(isv.theta, before.theta);  // a failure leaves the state unchanged
        continue;
      }
      EXPECT_GT(isv.theta, 0.0);
      EXPECT_LT(isv.theta, 1.0);
      EXPECT_GE(r.dS_compaction, 0.0) << i;
      EXPECT_GE(r.dS_heat, 0.0) << i;
      EXPECT_GE(r.dS_strength, 0.0) << i;
      EXPECT_TRUE(std::isfinite(r.usm));
      for (double s : r.s) EXPECT_TRUE(std::isfinite(s));
    }
  }
}

TEST(Update, ZeroTimeStepChangesNothing) {
  const Material m = sand();
  CeIsv isv = initial(m);
  isv.lambda = {1e-4, 0, 0, 0, 0};
  isv.e = {-(1 - isv.theta) * 1e-4, 0, 0, 0, 0};
  const CeIsv before = isv;
  CellInput in;
  in.rho_new = isv.rho_old;
  const CellResult r = update_cell(update_constants(m), ModelLevels{}, in, isv);
  ASSERT_EQ(r.status, UpdateStatus::kOk);
  EXPECT_EQ(isv.theta, before.theta);
  EXPECT_EQ(isv.chi, before.chi);
  EXPECT_DOUBLE_EQ(isv.lambda[0], before.lambda[0]);
  EXPECT_EQ(r.entropy_production, 0.0);
}

TEST(Update, BadInputIsReportedAndChangesNothing) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const CeIsv good = initial(m);
  auto expect_bad = [&](CellInput in, CeIsv isv) {
    const CeIsv before = isv;
    EXPECT_EQ(update_cell(k, ModelLevels{}, in, isv).status, UpdateStatus::kBadInput);
    EXPECT_EQ(isv.theta, before.theta);
  };
  CellInput in = uniaxial(0.4, 0.41, 1e-3, 0.0);
  CellInput bad = in;
  bad.dt = -1.0;
  expect_bad(bad, good);
  bad = in;
  bad.rho_new = 0.0;
  expect_bad(bad, good);
  bad = in;
  bad.D[3] = nan;
  expect_bad(bad, good);
  CeIsv isv = good;
  isv.theta = 1.0;
  expect_bad(in, isv);
  isv = good;
  isv.rho_old = -1.0;
  expect_bad(in, isv);
}

}  // namespace
}  // namespace ver

namespace ver {
namespace {

/// Drives one cell through `steps` steps of uniaxial strain at `rate` (1/s, < 0 compresses),
/// with S held at its start (the kernel alone; the material-point driver adds the energy).
struct Drive {
  int ok = 0, failed = 0;
  CeIsv isv;
};

Drive drive(const UpdateConstants& k, const ModelLevels& levels, CeIsv isv, double rate_per_s,
            double total_strain, int steps, double p) {
  Drive d;
  const double rate = units::convert(rate_per_s, units::kStrainRate, units::kSI, units::kModel);
  const double dt = std::abs(total_strain / rate) / steps;
  for (int i = 0; i < steps; ++i) {
    CellInput in;
    in.D = {rate, 0, 0, 0, 0, 0};
    in.dt = dt;
    in.rho_new = isv.rho_old * std::exp(-rate * dt);
    in.p_old = p;
    const CellResult r = update_cell(k, levels, in, isv);
    if (r.status != UpdateStatus::kOk) {
      ++d.failed;
      break;
    }
    ++d.ok;
    EXPECT_GT(isv.theta, 0.0);
    EXPECT_LT(isv.theta, 1.0);
    EXPECT_GE(r.entropy_production, 0.0);
    for (double s : r.s) EXPECT_TRUE(std::isfinite(s));
    EXPECT_TRUE(std::isfinite(r.usm) && r.usm > 0.0);
    isv.rho_old = in.rho_new;
  }
  d.isv = isv;
  return d;
}

TEST(UpdateExtremes, StrainRatesFromQuasiStaticToHypervelocity) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  for (double rate : {1e-3, 1.0, 1e3, 1e5, 1e7, 1e9}) {
    const Drive d = drive(k, ModelLevels{}, initial(m), -rate, 0.5, 200, 0.5);
    EXPECT_EQ(d.failed, 0) << rate;
    EXPECT_LT(d.isv.theta, m.dc.theta_init) << rate;  // it compacted
  }
}

TEST(UpdateExtremes, StiffAndNearlyElasticRelaxation) {
  // tau0 x 1e-9 lowers the flow stress only logarithmically (tau ~ exp(D0/s)); tau0 x 1e9 keeps
  // the whole elastic strain. Both run the same path without failure.
  const Material m = sand();
  for (double rate : {1e3, 1e7}) {
    double strain[3] = {0, 0, 0};
    int i = 0;
    for (double scale : {1e-9, 1.0, 1e9}) {
      UpdateConstants k = update_constants(m);
      k.strength.compression.tau0 *= scale;
      k.strength.tension.tau0 *= scale;
      const Drive d = drive(k, ModelLevels{}, initial(m), -rate, 0.2, 100, 0.5);
      EXPECT_EQ(d.failed, 0) << scale << " " << rate;
      strain[i++] = std::sqrt(eos::contract(d.isv.lambda, d.isv.lambda));
    }
    EXPECT_LT(strain[0], strain[1]) << rate;
    EXPECT_LT(strain[1], strain[2]) << rate;
    EXPECT_GT(strain[2], 0.1) << rate;  // ~ sqrt(2/3) of the 0.2 strain over rho ~ 0.5
  }
}

TEST(UpdateExtremes, CompactionTowardsFullDensityAndExpansionTowardsVoid) {
  const Material m = sand();
  const UpdateConstants k = update_constants(m);
  // Compression far above pc: theta0(p) -> 0, the pores close (given the 0.2 ms of a 1e3 1/s
  // path; at 1e5 1/s the kinetic lags behind the compression).
  // Strain 2: rho = 0.4 e^2 = 2.96 g/cm3, above rho0s, so the pores must close.
  const Drive c = drive(k, ModelLevels{}, initial(m), -1e3, 2.0, 400, 50.0);
  EXPECT_EQ(c.failed, 0);
  EXPECT_LT(c.isv.theta, 0.05);
  // A hot gas with the pores open: it pushes theta towards 1 and never past it.
  CeIsv hot = initial(m);
  hot.S_old = 2.0 * hot.c * k.eos.gas.cv * 8.0;
  hot.chi = hot.S_old;
  ModelLevels adiabatic;
  adiabatic.heat = HeatExchange::kAdiabatic;
  const Drive e = drive(k, adiabatic, hot, 1e5, 0.5, 200, 0.0);
  EXPECT_EQ(e.failed, 0);
  EXPECT_GT(e.isv.theta, m.dc.theta_init);
}

TEST(UpdateExtremes, TensionUsesTheTensileConstantsAndStaysFinite) {
  const Material m = sand();
  UpdateConstants k = update_constants(m);
  k.strength.tension.D0 = 0.1 * k.strength.compression.D0;  // a weak tensile solid
  const Drive d = drive(k, ModelLevels{}, initial(m), 1e4, 0.02, 100, -0.05);
  EXPECT_EQ(d.failed, 0);
}

}  // namespace
}  // namespace ver
