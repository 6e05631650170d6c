// `ver point` end to end: runs the built tool (VER_CLI_PATH) and checks output and exit codes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "test_point_support.hpp"

namespace {

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         fmt::format("ver_test_point_{}_{}", ::getpid(), name);
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

CliRun ver(const std::string& args) {
  CliRun run;
#ifdef VER_CLI_PATH
  const std::filesystem::path err = temp("err");
  const std::string command = fmt::format("'{}' --vp-data '{}' point {} 2>'{}'", VER_CLI_PATH,
                                          VER_DATA_DIR "/VP_data", args, err.string());
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = slurp(err);
  std::filesystem::remove(err);
#else
  (void)args;
#endif
  return run;
}

#ifdef VER_CLI_PATH
#define REQUIRE_CLI() (void)0
#else
#define REQUIRE_CLI() GTEST_SKIP() << "the ver_cli target is not built (VER_BUILD_CLI=OFF)"
#endif

TEST(PointCli, UniaxialStrainFromOptions) {
  REQUIRE_CLI();
  const std::filesystem::path summary = temp("summary.json");
  const CliRun r = ver(fmt::format(
      "SAND --uniaxial-strain --rate 1e5 --to-density 0.8 --summary '{}'", summary.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# step,segment,t_s,dt_s,rho_g_cm3,e_kJ_g,S_kJ_gK,theta,", 0), 0u);
  const point_test::Csv c = point_test::parse_csv(r.out);
  EXPECT_NEAR(c.rows.back()[c.index("rho_g_cm3")], 0.8, 1e-12);
  EXPECT_NE(r.err.find("energy balance"), std::string::npos) << r.err;
  const std::string json = slurp(summary);
  std::filesystem::remove(summary);
  EXPECT_NE(json.find("\"status\": \"ok\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"relative_error\": "), std::string::npos) << json;
  EXPECT_NE(json.find("\"rejected_substeps\": "), std::string::npos) << json;
  EXPECT_NE(json.find("\"provenance\": {"), std::string::npos) << json;
  EXPECT_NE(json.find("\"command_line\": "), std::string::npos) << json;
}

TEST(PointCli, PathFileAndOverrides) {
  REQUIRE_CLI();
  const std::filesystem::path path = temp("a.path");
  std::ofstream(path) << "uniaxial_strain rate = 1e5 density = 0.6\n"
                         "uniaxial_strain rate = 1e5 density = 0.55\n";
  const CliRun r = ver(fmt::format("SAND --path '{}' --tolerance 1e-3 --quiet", path.string()));
  std::filesystem::remove(path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const point_test::Csv c = point_test::parse_csv(r.out);
  EXPECT_EQ(c.rows.back()[c.index("segment")], 2.0);
  EXPECT_NEAR(c.rows.back()[c.index("rho_g_cm3")], 0.55, 1e-12);
}

TEST(PointCli, UsageErrorsNameTheOption) {
  REQUIRE_CLI();
  CliRun r = ver("SAND --rate 1e5 --to-density 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exactly one of --uniaxial-strain"), std::string::npos) << r.err;
  r = ver("SAND --uniaxial-strain --rate -1e5 --to-density 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--rate: -100000 1/s is not allowed with a density end"), std::string::npos)
      << r.err;
  r = ver("SAND --uniaxial-strain --rate 1e5 --to-density 2 --duration 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exactly one end"), std::string::npos) << r.err;
  r = ver("SAND --uniaxial-strain --rate 1e5 --to-density 2 --tolerance 0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--tolerance: '0.5' is not allowed"), std::string::npos) << r.err;
  r = ver("SAND --path x.path --rate 1e5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--path cannot be combined"), std::string::npos) << r.err;
}

TEST(PointCli, PathFileErrorsNameFileLineKey) {
  REQUIRE_CLI();
  const std::filesystem::path path = temp("bad.path");
  std::ofstream(path) << "# bad\nuniaxial_strain rate = 1e5 densty = 2\n";
  const CliRun r = ver(fmt::format("SAND --path '{}'", path.string()));
  std::filesystem::remove(path);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(path.string() + ":2: key densty: not a key of a uniaxial_strain segment"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(PointCli, FailedRunExitsWithThree) {
  REQUIRE_CLI();
  const CliRun r = ver("SAND --uniaxial-strain --rate 1e5 --to-density 2 --max-steps 5");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("the step cap max_steps = 5 was reached"), std::string::npos) << r.err;
  const std::size_t rows = point_test::parse_csv(r.out).size();  // the initial state + steps
  EXPECT_GE(rows, 2u);
  EXPECT_LE(rows, 6u);
}

}  // namespace
