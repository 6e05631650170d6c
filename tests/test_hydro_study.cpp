// The behind-shock extractor (driver_stub/hydro/output/shock_state.hpp) on synthetic profiles with
// known answers (a smeared steady shock obeying the jump conditions, an unshocked and an
// overrun target) and on a real sand run, where the Rankine-Hugoniot mass and momentum
// conditions must hold within the stated uncertainties; `ver shock` on that run.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "driver_stub/hydro/output/run.hpp"
#include "driver_stub/hydro/output/shock_state.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

namespace fs = std::filesystem;
using ver::hydro::MaterialProfile;
using ver::test::slurp;

constexpr double kRho0 = 0.4, kUs = 2.0e5, kUp = 1.0e5;  // g/cm3, cm/s
constexpr double kRho1 = kRho0 * kUs / (kUs - kUp);      // 0.8 g/cm3
constexpr double kP1 = kRho0 * kUs * kUp;                // 8e9 dyn/cm2
constexpr double kCell = 0.005, kX0 = 1.0;               // cm: cell size, target's left end

/// A steady shock at time t: the target starts at kX0; the interface moves at up, the front
/// at Us, smeared by tanh over `width` cm; the driver fills the cells left of the interface.
MaterialProfile steady_shock(double t, double width) {
  MaterialProfile m;
  m.t = t;
  const double xi = kX0 + kUp * t, xf = kX0 + kUs * t;
  for (int j = 0; j < 600; ++j) {
    const double lo = j * kCell, hi = lo + kCell, x = lo + 0.5 * kCell;
    const double behind = 0.5 * (1.0 - std::tanh((x - xf) / width));
    m.x.push_back(x);
    m.vf.push_back(std::clamp((hi - xi) / kCell, 0.0, 1.0));
    m.rho.push_back(kRho0 + (kRho1 - kRho0) * behind);
    m.p.push_back(kP1 * behind);
    m.u.push_back(kUp * behind);
  }
  return m;
}

TEST(ShockState, SteadySyntheticShockGivesTheJumpState) {
  std::vector<MaterialProfile> run;
  for (const double t : {0.0, 2e-6, 3e-6, 4e-6, 5e-6}) run.push_back(steady_shock(t, 1.5 * kCell));
  const ver::hydro::ShockState s = ver::hydro::shock_state(run);
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_EQ(s.t, 5e-6);
  EXPECT_EQ(s.profiles, 3);
  EXPECT_NEAR(s.layer.x_interface, kX0 + kUp * 5e-6, 1e-12);
  EXPECT_NEAR(s.layer.x_front, kX0 + kUs * 5e-6, 0.05 * kCell);
  EXPECT_NEAR(s.rho0, kRho0, 1e-9);
  EXPECT_NEAR(s.p.value, kP1, 1e-6 * kP1);
  EXPECT_NEAR(s.up.value, kUp, 1e-6 * kUp);
  EXPECT_NEAR(s.us.value, kUs, s.us.err);
  EXPECT_LT(s.us.err, 0.01 * kUs);
  // the layer mean misses the mass of the smeared front's rear half: within the uncertainty
  EXPECT_NEAR(s.rho.value, kRho1, s.rho.err);
  EXPECT_GT(s.rho.err, 0.0);
  EXPECT_LT(s.rho.err, 0.03 * kRho1);
  EXPECT_NEAR(s.rho_rh.value, kRho1, std::max(s.rho_rh.err, 1e-3 * kRho1));
  EXPECT_NEAR(s.pxx_rh.value, kP1, std::max(s.pxx_rh.err, 1e-3 * kP1));
  std::printf("synthetic: rho %.4f +- %.4f, p %.4f GPa, Us %.4f +- %.4f km/s\n", s.rho.value,
              s.rho.err, s.p.value / 1e10, s.us.value / 1e5, s.us.err / 1e5);
}

TEST(ShockState, MomentumJumpUsesTheNormalStressNotThePressure) {
  // with strength the solid carries a deviator: p = pxx + s_xx, s_xx = -0.3 pxx behind the
  // front; the layer and the jump condition follow pxx = p - s_xx
  std::vector<MaterialProfile> run;
  for (const double t : {3e-6, 4e-6, 5e-6}) {
    MaterialProfile m = steady_shock(t, 1.5 * kCell);
    for (std::size_t j = 0; j < m.p.size(); ++j) {
      m.sxx.push_back(-0.3 * m.p[j]);
      m.p[j] *= 0.7;
    }
    run.push_back(m);
  }
  const ver::hydro::ShockState s = ver::hydro::shock_state(run);
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_NEAR(s.pxx.value, kP1, 1e-6 * kP1);
  EXPECT_NEAR(s.p.value, 0.7 * kP1, 1e-6 * kP1);
  EXPECT_NEAR(s.pxx_rh.value, s.pxx.value, std::max(s.pxx_rh.err, 1e-3 * kP1));
}

TEST(ShockState, UncertaintyGrowsWithTheFrontWidth) {
  std::vector<MaterialProfile> sharp, smeared;
  for (const double t : {3e-6, 4e-6, 5e-6}) {
    sharp.push_back(steady_shock(t, 1.0 * kCell));
    smeared.push_back(steady_shock(t, 6.0 * kCell));
  }
  const auto a = ver::hydro::shock_state(sharp);
  const auto b = ver::hydro::shock_state(smeared);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_GT(b.layer.front_width, 3.0 * a.layer.front_width);
  EXPECT_GT(b.rho.err, a.rho.err);
  EXPECT_NEAR(a.rho.value, kRho1, a.rho.err);
  EXPECT_NEAR(b.rho.value, kRho1, b.rho.err);
}

TEST(ShockState, UnshockedOrOverrunTargetsHaveNoState) {
  MaterialProfile rest = steady_shock(0.0, kCell);
  for (auto& p : rest.p) p = 1e6;
  EXPECT_FALSE(ver::hydro::shocked_layer(rest).found);
  EXPECT_EQ(ver::hydro::shocked_layer(rest).reason, "not shocked");
  const MaterialProfile overrun = steady_shock(9.9e-6, kCell);  // front at 2.98 cm of 3
  EXPECT_FALSE(ver::hydro::shocked_layer(overrun).found);
  const auto s = ver::hydro::shock_state({rest, steady_shock(4e-6, kCell), overrun});
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("the last profile"), std::string::npos) << s.reason;
  const auto one = ver::hydro::shock_state({rest, steady_shock(4e-6, kCell)});
  EXPECT_FALSE(one.ok);
  EXPECT_NE(one.reason.find("1 profile"), std::string::npos) << one.reason;
}

std::string sand_deck() {
  ver::test::CopperOnSand d;
  d.tstop = 2.2e-6;
  d.edit = 0.44e-6;
  d.cells = 300;
  d.x1 = 2.5;
  d.flyer_end = 1.0;
  d.velocity = 5.0e5;
  return ver::test::copper_on_sand_deck(d);
}

/// The sand run into its own directory (CTest runs the tests of this file in parallel).
fs::path sand_run(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("hydro_study_sand_" + name);
  fs::remove_all(dir);
  ver::hydro::Hydro h = ver::test::make(sand_deck(), "sand5.in");
  ver::hydro::RunOptions o;
  o.out_dir = dir;
  o.log = nullptr;
  EXPECT_TRUE(ver::hydro::run_deck(h, o).completed);
  return dir;
}

TEST(ShockState, SandRunObeysTheJumpConditionsWithinItsUncertainty) {
  std::string material;
  const auto profiles = ver::hydro::read_profiles(sand_run("jump"), material);
  EXPECT_EQ(material, "sand");
  ASSERT_EQ(profiles.size(), 6u);
  const ver::hydro::ShockState s = ver::hydro::shock_state(profiles);
  ASSERT_TRUE(s.ok) << s.reason;
  std::printf(
      "sand 5 km/s: pxx %.3f +- %.3f GPa (RH %.3f +- %.3f), rho %.4f +- %.4f (RH %.4f +- %.4f), "
      "up %.4f +- %.4f, Us %.4f +- %.4f km/s\n",
      s.pxx.value / 1e10, s.pxx.err / 1e10, s.pxx_rh.value / 1e10, s.pxx_rh.err / 1e10, s.rho.value,
      s.rho.err, s.rho_rh.value, s.rho_rh.err, s.up.value / 1e5, s.up.err / 1e5, s.us.value / 1e5,
      s.us.err / 1e5);
  EXPECT_NEAR(s.rho0, 0.4, 1e-4);
  EXPECT_GT(s.us.value, s.up.value);
  EXPECT_GT(s.up.value, 3.0e5);  // the copper's impedance holds most of the 5 km/s
  EXPECT_LT(s.up.value, 5.0e5);
  // mass: rho0 Us = rho (Us - up); momentum: p = rho0 Us up
  EXPECT_NEAR(s.rho.value, s.rho_rh.value, std::hypot(s.rho.err, s.rho_rh.err));
  EXPECT_NEAR(s.pxx.value, s.pxx_rh.value, std::hypot(s.pxx.err, s.pxx_rh.err));
  // the bands are narrow enough for the checks to mean something
  EXPECT_LT(s.rho.err, 0.1 * s.rho.value);
  EXPECT_LT(s.pxx_rh.err, 0.1 * s.pxx_rh.value);
}

std::pair<int, std::string> tool(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(ShockCli, PrintsTheStateOrSaysWhyNot) {
  const auto [code, out] = tool(fmt::format("{} shock {}", VER_CLI_PATH, sand_run("cli").string()));
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("\"status\": \"ok\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"pxx_rankine_hugoniot\""), std::string::npos) << out;
  const fs::path empty = fs::path(testing::TempDir()) / "hydro_study_empty";
  fs::create_directories(empty);
  const auto [code2, out2] = tool(fmt::format("{} shock {}", VER_CLI_PATH, empty.string()));
  EXPECT_EQ(code2, 1) << out2;
  EXPECT_NE(out2.find("no profile_NNNN.csv"), std::string::npos) << out2;
}

TEST(StudyTool, QuickModeWritesTheTableAndThePlot) {
  const fs::path out = fs::path(testing::TempDir()) / "hydro_study_quick";
  fs::remove_all(out);
  const std::string src = VER_SOURCE_DIR;
  const auto [code, log] =
      tool(fmt::format("/usr/bin/python3 {}/tools/study.py --quick --ver {} --out {}", src,
                       VER_CLI_PATH, out.string()));
  ASSERT_EQ(code, 0) << log;
  const std::string csv = slurp(out / "results.csv");
  int lines = 0, ok = 0;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    ++lines;
    if (line.find(",ok,") != std::string::npos || line.ends_with(",ok")) ++ok;
  }
  EXPECT_EQ(lines, 12) << csv;  // header + 4 grids + 4 levels + NTOL + CFL + 2 threads
  EXPECT_GE(ok, 9) << csv;      // the coarsest grid may be too coarse for a layer
  const std::string md = slurp(out / "results.md");
  for (const char* part :
       {"Grid convergence", "no heat exchange", "temperature equilibrium", "pressure equilibrium",
        "no strength", "NTOL 1e-06", "CFL 0.8", "2 threads", "cores"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  const auto [pcode, plog] =
      tool(fmt::format("/usr/bin/python3 {}/tools/plot_pareto.py {} {}", src,
                       (out / "results.json").string(), (out / "pareto.png").string()));
  EXPECT_EQ(pcode, 0) << plog;
  EXPECT_GT(fs::file_size(out / "pareto.png"), 1000u);
}

}  // namespace
