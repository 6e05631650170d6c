// Steady flow stress of the solid at the two yield points of the eq. 17 fit (report 3.2).
//
// Stationary solution: with the elastic strain constant, da/dt = D'/rho - a/tau = 0 gives
// |s2| = 2 G tau(|s2|) |D'|, and the backward-Euler return has exactly the same fixed point.
// Two kinematics:
//  - the deviator of uniaxial strain, D' = edot (2/3, -1/3, -1/3): |D'| = sqrt(2/3) edot, so
//    Y = sqrt(3/2) |s2| obeys Y / tau = 2 G edot, the stationary relation behind eq. 17. The
//    fit as printed then gives a flow stress 0.4 % (1e-2 1/s) and 1.2 % (1e3 1/s) below Y1 and
//    Y2 (its M term has eps = Y/4G instead of s/2G = sqrt(2/3) Y/2G); the self-consistent fit
//    gives Y1 and Y2 themselves.
//  - uniaxial stress with plastic incompressibility, D' = edot (1, -1/2, -1/2): |D'| =
//    sqrt(3/2) edot, so Y / tau = 3 G edot: the material flows as it would at 3/2 times the
//    rate under the relation of eq. 17, i.e. a few percent above Y1 and Y2 (1.8 % and 3.5 % for
//    the report's sand).
#include <gtest/gtest.h>

#include <cmath>

#include "common/roots.hpp"
#include "common/units.hpp"
#include "eos_module/phases.hpp"
#include "ep_module/update.hpp"

namespace ver {
namespace {

Material sand(std::optional<YieldFitForm> form) {
  MaterialResult r = load_material(VER_DATA_DIR "/VP_data", "SAND", form);
  EXPECT_TRUE(r.material.has_value()) << format_all(r.errors);
  return *r.material;
}

/// Drives the cell at constant density with deviatoric rate edot * shape until steady.
double steady_flow_stress(const Material& m, double edot_per_s, const Sym6& shape) {
  UpdateConstants k = update_constants(m);
  k.compaction.psi00 = 0.0;  // keep theta (and so G2) at its initial value
  ModelLevels levels;
  levels.heat = HeatExchange::kAdiabatic;
  CeIsv isv;
  isv.c = m.dc.c_init;
  isv.theta = m.dc.theta_init;
  isv.rho_old = m.input[Key::RHO];
  const double edot = units::convert(edot_per_s, units::kStrainRate, units::kSI, units::kModel);
  CellInput in;
  for (int i = 0; i < 6; ++i) in.D[i] = edot * shape[i];
  in.rho_new = isv.rho_old;
  in.p_old = m.gc.p0;
  // 0.05 of strain in 2000 steps: many relaxation times at the flow stress.
  in.dt = 0.05 / edot / 2000;
  double previous = 0.0, s2 = 0.0;
  for (int step = 0; step < 2000; ++step) {
    const CellResult r = update_cell(k, levels, in, isv);
    EXPECT_EQ(r.status, UpdateStatus::kOk);
    previous = s2;
    s2 = 2.0 * eos::solid_shear_modulus(k.eos.solid, isv.rho_old * (1 - isv.c) / (1 - isv.theta)) *
         isv.rho_old * std::sqrt(eos::contract(isv.lambda, isv.lambda));
  }
  EXPECT_NEAR(s2, previous, 1e-10 * s2);  // steady
  return std::sqrt(1.5) * s2;
}

const Sym6 kUniaxialStrainDeviator{2.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0, 0, 0, 0};
const Sym6 kUniaxialStress{1.0, -0.5, -0.5, 0, 0, 0};

TEST(FlowStress, SelfConsistentFitReproducesBothYieldPoints) {
  const Material m = sand(YieldFitForm::kSelfConsistent);
  const double Y1 = m.input[Key::Y1C], Y2 = m.input[Key::Y2C];
  EXPECT_NEAR(steady_flow_stress(m, 1e-2, kUniaxialStrainDeviator) / Y1, 1.0, 1e-8);
  EXPECT_NEAR(steady_flow_stress(m, 1e3, kUniaxialStrainDeviator) / Y2, 1.0, 1e-8);
}

TEST(FlowStress, PrintedFitIsBelowTheYieldPointsByItsMTerm) {
  const Material m = sand(YieldFitForm::kAsPrinted);
  const double Y1 = m.input[Key::Y1C], Y2 = m.input[Key::Y2C];
  const double r1 = steady_flow_stress(m, 1e-2, kUniaxialStrainDeviator) / Y1 - 1.0;
  const double r2 = steady_flow_stress(m, 1e3, kUniaxialStrainDeviator) / Y2 - 1.0;
  // docs/model.md section 2: about -0.4 % and -1.2 %.
  EXPECT_LT(r1, -0.003);
  EXPECT_GT(r1, -0.005);
  EXPECT_LT(r2, -0.010);
  EXPECT_GT(r2, -0.014);
}

/// The flow stress the stationary relation Y / tau(sqrt(2/3) Y) = factor G edot gives.
double stationary_root(const Material& m, double edot_per_s, double factor) {
  const RelaxationFit& fit = m.dc.compression;
  const double G = m.dc.G, N0 = m.input[Key::AN2], M = m.input[Key::AM2];
  const double edot = units::convert(edot_per_s, units::kStrainRate, units::kSI, units::kModel);
  auto gap = [&](double Y) {
    const double s = std::sqrt(2.0 / 3.0) * Y;
    return std::log(Y) - (std::log(fit.tau0) + fit.D0 / s - std::log(N0 + M * s / (2 * G))) -
           std::log(factor * G * edot);
  };
  const RootResult r = brent(gap, 1e-3, 10.0, gap(1e-3), gap(10.0), 1e-14, 0.0, 200);
  EXPECT_TRUE(r.converged);
  return r.x;
}

TEST(FlowStress, UniaxialStressFollowsItsOwnStationaryRelation) {
  const Material m = sand(YieldFitForm::kSelfConsistent);
  for (double edot : {1e-2, 1e3}) {
    const double Y = steady_flow_stress(m, edot, kUniaxialStress);
    EXPECT_NEAR(Y / stationary_root(m, edot, 3.0), 1.0, 1e-8) << edot;
    // and the uniaxial-strain deviator obeys the relation of eq. 17 (2 G edot)
    EXPECT_NEAR(
        steady_flow_stress(m, edot, kUniaxialStrainDeviator) / stationary_root(m, edot, 2.0), 1.0,
        1e-8);
  }
  // The 3G/2G difference raises the flow stress by a few percent at the fit's points.
  const double low = steady_flow_stress(m, 1e-2, kUniaxialStress) / m.input[Key::Y1C] - 1.0;
  const double high = steady_flow_stress(m, 1e3, kUniaxialStress) / m.input[Key::Y2C] - 1.0;
  EXPECT_GT(low, 0.01);
  EXPECT_LT(low, 0.03);
  EXPECT_GT(high, 0.02);
  EXPECT_LT(high, 0.05);
}

}  // namespace
}  // namespace ver
