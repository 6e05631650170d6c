// The CI subset of the extremes matrix (tools/extremes.py, docs/robustness.md): the hardest
// cases on small meshes (0.025 cm cells, short times), checked at 16 times of each run: every value
// finite, rho > 0 and T > 0 of every material present, 0 < theta < 1 in every sand cell, the sand's
// entropy never below its uniform initial value (nothing conducts heat between cells) and, in
// Lagrangian mode, never falling in a cell from one check to the next, mass conserved to 1e-12
// and the energy balance within 1e-2 (the bound of the matrix).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/materials/ver_material.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

struct ExtremeCase {
  const char* name;
  double rho;  // initial sand density, g/cm3
  double v;    // impact velocity, km/s
  double cfl;
  double lgep;  // shift of LGEP1, LGEP2 (tau0 x 10^-lgep, D0 unchanged: eq. 17)
  bool spall;   // thin flyer with a free rear on a sand plate with a free rear
  const char* mode;
  double tstop;  // s
};

constexpr double kDx = 0.05;          // cm
constexpr double kCvRef = 8.703e10;   // the sand's cvs, erg/(g eV), the entropy scale
constexpr double kEntropyTol = 1e-6;  // of kCvRef
constexpr double kMassTol = 1e-12;
constexpr int kChecks = 16;  // states checked per run, evenly spaced in time
constexpr double kEnergyTol = 1e-2;

std::string extreme_deck(const ExtremeCase& c) {
  ver::test::CopperOnSand d;
  d.mode = c.mode;
  d.tstop = c.tstop;
  d.cfl = c.cfl;
  d.velocity = c.v * 1e5;
  d.rho = c.rho;
  d.flyer_end =
      c.spall ? 0.2
              : std::max(1.0, std::ceil(1.1 * c.tstop * (3.94 + 1.49 * c.v) * 1e5 / 0.5) * 0.5);
  d.x1 = d.flyer_end + (c.spall ? 1.0 : 1.5);
  d.cells = static_cast<int>(std::lround(d.x1 / kDx));
  if (c.lgep != 0.0) d.matep = fmt::format(" LGEP1 = {} LGEP2 = {}", -2.0 + c.lgep, 3.0 + c.lgep);
  if (c.spall) d.left = "left free";
  return ver::test::copper_on_sand_deck(d);
}

int column(const ver::hydro::Material& m, const std::string& key) {
  for (int r = 0; r < m.nxv(); ++r)
    if (m.vars[r].key == key) return r;
  return -1;
}

struct Extremes {
  double p_min = 0.0;    // lowest sand pressure, dyn/cm2
  double rho_max = 0.0;  // highest sand density, g/cm3
};

/// The checks of the header at the current state; returns the sand's pressure and density
/// extremes.
Extremes check_state(const ver::hydro::Hydro& h, double s0) {
  const auto& s = h.state;
  Extremes x;
  for (double xn : s.x) EXPECT_TRUE(std::isfinite(xn));
  for (double u : s.u) EXPECT_TRUE(std::isfinite(u));
  for (double q : s.q) EXPECT_TRUE(std::isfinite(q) && q >= 0.0);
  for (int k = 0; k < h.nmat(); ++k) {
    const auto& f = s.mats[k];
    const auto& m = h.materials[k];
    const bool ver_material = ver::hydro::ver_model_of(*m.model) != nullptr;
    const int tet = column(m, "TET"), ent = column(m, "ENT");
    if (ver_material) {
      EXPECT_GE(tet, 0);
      EXPECT_GE(ent, 0);
    }
    for (int j = 0; j < s.cells; ++j) {
      if (!f.present(j)) continue;
      SCOPED_TRACE(fmt::format("t = {} s, cycle {}, {} in cell {}", s.t, s.cycle, m.name, j + 1));
      for (const double v : {f.vol[j], f.mass[j], f.rho[j], f.e[j], f.p[j], f.T[j], f.cs[j]})
        EXPECT_TRUE(std::isfinite(v));
      for (int r = 0; r < 6; ++r) EXPECT_TRUE(std::isfinite(f.s[6 * j + r]));
      for (int r = 0; r < m.nxv(); ++r) EXPECT_TRUE(std::isfinite(f.xv[m.nxv() * j + r]));
      EXPECT_GT(f.rho[j], 0.0);
      EXPECT_GT(f.T[j], 0.0);
      if (!ver_material) continue;
      const double theta = f.xv[m.nxv() * j + tet];
      EXPECT_GT(theta, 0.0);
      EXPECT_LT(theta, 1.0);
      EXPECT_GE(f.xv[m.nxv() * j + ent] - s0, -kEntropyTol * kCvRef);
      x.p_min = std::min(x.p_min, f.p[j]);
      x.rho_max = std::max(x.rho_max, f.rho[j]);
    }
  }
  EXPECT_GT(s.counters.theta_min, 0.0);
  EXPECT_LT(s.counters.theta_max, 1.0);
  const ver::hydro::BalanceReport b = ver::hydro::balance(h);
  EXPECT_LE(std::abs(b.mass_error), kMassTol);
  EXPECT_LE(std::abs(b.energy_error), kEnergyTol);
  return x;
}

/// The sand's initial (uniform) entropy.
double initial_entropy(const ver::hydro::Hydro& h) {
  for (int k = 0; k < h.nmat(); ++k) {
    const auto& m = h.materials[k];
    if (ver::hydro::ver_model_of(*m.model) == nullptr) continue;
    const int ent = column(m, "ENT");
    const auto& f = h.state.mats[k];
    double lo = INFINITY, hi = -INFINITY;
    for (int j = 0; j < h.state.cells; ++j) {
      if (!f.present(j)) continue;
      lo = std::min(lo, f.xv[m.nxv() * j + ent]);
      hi = std::max(hi, f.xv[m.nxv() * j + ent]);
    }
    EXPECT_LE(hi - lo, kEntropyTol * kCvRef);
    return lo;
  }
  ADD_FAILURE() << "no VER material";
  return 0.0;
}

/// The sand's entropy per cell (NaN where there is none).
std::vector<double> sand_entropy(const ver::hydro::Hydro& h) {
  std::vector<double> out(static_cast<std::size_t>(h.state.cells), NAN);
  for (int k = 0; k < h.nmat(); ++k) {
    const auto& m = h.materials[k];
    if (ver::hydro::ver_model_of(*m.model) == nullptr) continue;
    const int ent = column(m, "ENT");
    const auto& f = h.state.mats[k];
    for (int j = 0; j < h.state.cells; ++j)
      if (f.present(j)) out[j] = f.xv[m.nxv() * j + ent];
  }
  return out;
}

class HydroExtremes : public ::testing::TestWithParam<ExtremeCase> {};

TEST_P(HydroExtremes, StaysPhysicalAndConserves) {
  const ExtremeCase& c = GetParam();
  ver::hydro::Hydro h = ver::test::make(extreme_deck(c), fmt::format("{}.in", c.name));
  const double s0 = initial_entropy(h);
  const bool lagrangian = std::string(c.mode) == "lagrangian";
  std::vector<double> entropy = sand_entropy(h);
  Extremes seen;
  for (int part = 1; part <= kChecks; ++part) {
    ver::test::run_to(h, c.tstop * part / kChecks);
    const Extremes now = check_state(h, s0);
    if (lagrangian) {  // a cell is a material element: its entropy can only grow
      const std::vector<double> later = sand_entropy(h);
      for (int j = 0; j < h.state.cells; ++j) {
        if (!std::isfinite(entropy[j]) || !std::isfinite(later[j])) continue;
        EXPECT_GE(later[j] - entropy[j], -kEntropyTol * kCvRef)
            << "cell " << j + 1 << " at t = " << h.state.t << " s";
      }
      entropy = later;
    }
    if (HasFailure()) return;
    seen.p_min = std::min(seen.p_min, now.p_min);
    seen.rho_max = std::max(seen.rho_max, now.rho_max);
  }
  EXPECT_EQ(h.state.t, c.tstop);
  EXPECT_GT(seen.rho_max, 1.001 * c.rho) << "the impact must have compressed the sand";
  if (c.spall) {
    EXPECT_LT(seen.p_min, -1e6) << "the spall case must reach tension in the sand";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Hardest, HydroExtremes,
    ::testing::Values(
        ExtremeCase{"rho0p05_v20", 0.05, 20.0, 0.5, 0.0, false, "lagrangian", 4.6e-7},
        ExtremeCase{"rho2p63_v20", 2.63, 20.0, 0.5, 0.0, false, "eulerian", 4.6e-7},
        ExtremeCase{"rho2p63_v0p01", 2.63, 0.01, 0.5, 0.0, false, "lagrangian", 5e-6},
        ExtremeCase{"spall_rho2p2", 2.2, 0.5, 0.5, 0.0, true, "eulerian", 1.5e-5},
        ExtremeCase{"spall_rho0p4", 0.4, 1.0, 0.5, 0.0, true, "lagrangian", 2e-5},
        ExtremeCase{"stiff_v15_cfl0p9", 0.4, 15.0, 0.9, 9.0, false, "eulerian", 6e-7},
        ExtremeCase{"elastic_v9", 0.4, 9.0, 0.5, -9.0, false, "lagrangian", 1e-6},
        ExtremeCase{"elastic_release", 0.4, 1.0, 0.5, -9.0, false, "lagrangian", 9.23e-6},
        ExtremeCase{"rho0p05_cfl0p05", 0.05, 1.0, 0.05, 0.0, false, "eulerian", 2e-6}),
    [](const ::testing::TestParamInfo<ExtremeCase>& i) { return std::string(i.param.name); });

}  // namespace
