// End-to-end tests of the ver command-line tool: runs the built binary (VER_CLI_PATH) on the
// project's VP_data and checks its output and exit codes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "ep_module/vp_keys.hpp"

namespace {

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

/// Runs `ver ARGS`, capturing stdout, stderr and the exit code.
CliRun ver_raw(const std::string& args) {
#ifdef VER_CLI_PATH
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / fmt::format("ver_test_cli_{}.err", ::getpid());
  const std::string command = fmt::format("'{}' {} 2>'{}'", VER_CLI_PATH, args, err_file.string());
  CliRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  run.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return run;
#else
  (void)args;
  return {};
#endif
}

/// Runs `ver --vp-data <project VP_data> ARGS`.
CliRun ver(const std::string& args) {
  return ver_raw(fmt::format("--vp-data '{}' {}", VER_DATA_DIR "/VP_data", args));
}

#ifdef VER_CLI_PATH
#define REQUIRE_CLI() (void)0
#else
#define REQUIRE_CLI() GTEST_SKIP() << "the ver_cli target is not built (VER_BUILD_CLI=OFF)"
#endif

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  return out;
}

/// The "value" of the JSON object under `key` (first occurrence), NaN when absent.
double json_value(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": {");
  if (at == std::string::npos) return std::nan("");
  const std::string tag = "\"value\": ";
  const std::size_t v = json.find(tag, at);
  if (v == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + v + tag.size(), nullptr);
}

/// The number on the first text-report line whose label is `label`, NaN when absent.
double report_value(const std::string& text, const std::string& label) {
  for (const std::string& line : lines(text)) {
    std::istringstream in(line);
    std::string first, value;
    if (in >> first >> value && first == label) return std::strtod(value.c_str(), nullptr);
  }
  return std::nan("");
}

TEST(Cli, HelpListsTheSubcommands) {
  REQUIRE_CLI();
  const CliRun run = ver("--help");
  EXPECT_EQ(run.code, 0);
  for (const char* sub : {"params", "eos", "hugoniot"})
    EXPECT_NE(run.out.find(sub), std::string::npos) << sub;
}

TEST(Cli, ParamsSandPrintsInputsAndDerivedConstants) {
  REQUIRE_CLI();
  const CliRun run = ver("params sand");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("\"material\": \"SAND\""), std::string::npos);
  for (const ver::KeyInfo& k : ver::kKeys)
    EXPECT_NE(run.out.find(fmt::format("\"{}\": {{", k.name)), std::string::npos) << k.name;
  const double rho0g = 1.4e-4 / (0.34 * 0.34);
  EXPECT_NEAR(json_value(run.out, "rho0g"), 0.0012110726643599, 1e-16);
  EXPECT_NEAR(json_value(run.out, "rho0g"), rho0g, 1e-18);
  EXPECT_NEAR(json_value(run.out, "theta_init"), (2.65 - 0.4) / (2.65 - rho0g), 1e-15);
  EXPECT_NEAR(json_value(run.out, "edot1"), 1e-2, 1e-15);  // 1/s
  EXPECT_NEAR(json_value(run.out, "edot2"), 1e3, 1e-9);
  EXPECT_GT(json_value(run.out, "tau0"), 0.0);
  EXPECT_GT(json_value(run.out, "D0"), 0.0);
  EXPECT_NE(run.out.find("\"fit_form\": \"printed\""), std::string::npos);
}

TEST(Cli, HugoniotPteIsCsvWithHeader) {
  REQUIRE_CLI();
  const CliRun run = ver("hugoniot SAND --kind pte --points 20");
  ASSERT_EQ(run.code, 0) << run.err;
  const std::vector<std::string> rows = lines(run.out);
  ASSERT_EQ(rows.size(), 21u);
  EXPECT_EQ(rows[0], "# p_GPa,rho_g_cm3,Us_km_s,up_km_s,T_K,theta,e_kJ_g,status");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = split(rows[i], ',');
    ASSERT_EQ(f.size(), 8u) << rows[i];
    for (std::size_t j = 0; j < 7; ++j) {
      char* end = nullptr;
      std::strtod(f[j].c_str(), &end);
      EXPECT_EQ(*end, '\0') << rows[i];
    }
    EXPECT_EQ(f[7], "ok") << rows[i];
  }
  EXPECT_NEAR(std::strtod(split(rows[1], ',')[0].c_str(), nullptr), 0.01, 1e-12);
  EXPECT_NEAR(std::strtod(split(rows[20], ',')[0].c_str(), nullptr), 60.0, 1e-9);
}

TEST(Cli, HugoniotSolidStartsAtTheSolidDensity) {
  REQUIRE_CLI();
  const CliRun run = ver("hugoniot SAND --kind solid --pmin 0.001 --pmax 1 --points 3");
  ASSERT_EQ(run.code, 0) << run.err;
  const std::vector<std::string> rows = lines(run.out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(std::strtod(split(rows[1], ',')[1].c_str(), nullptr), 2.65, 1e-2);
}

TEST(Cli, EosAtTheReferenceStateGivesP0AndT0) {
  REQUIRE_CLI();
  const CliRun run = ver("eos SAND --rho 0.4 --energy 0");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NEAR(report_value(run.out, "p"), 1e-4, 1e-10);  // GPa
  EXPECT_NEAR(report_value(run.out, "T"), 293.0, 1e-6);  // K
  EXPECT_NE(run.out.find("status: ok"), std::string::npos);
}

TEST(Cli, EosJsonInTemperatureForm) {
  REQUIRE_CLI();
  const CliRun run = ver("eos SAND --rho 0.4 --temperature 293 --json");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NEAR(json_value(run.out, "e"), 0.0, 1e-12);  // the input T comes first, then "e"
}

TEST(Cli, UnknownMaterialIsAnInputError) {
  REQUIRE_CLI();
  const CliRun run = ver("params NOSUCH");
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("VP_data"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("NOSUCH"), std::string::npos) << run.err;
}

TEST(Cli, BadOptionsExitWithTwo) {
  REQUIRE_CLI();
  const struct {
    const char* args;
    const char* named;
  } cases[] = {
      {"hugoniot SAND --kind pte --pmin 5 --pmax 1", "--pmax"},
      {"hugoniot SAND --kind pte --points 1", "--points"},
      {"hugoniot SAND --kind gas", "--kind"},
      {"eos SAND --rho -0.4 --energy 0", "--rho"},
      {"eos SAND --rho 0.4 --energy 0 --temperature 300", "--temperature"},
      {"eos SAND --rho 0.4", "--energy"},
      {"params SAND --fit sideways", "--fit"},
  };
  for (const auto& c : cases) {
    const CliRun run = ver(c.args);
    EXPECT_EQ(run.code, 2) << c.args;
    EXPECT_NE(run.err.find(c.named), std::string::npos) << c.args << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << c.args;
  }
}

TEST(Cli, RangeWarningsOnceOutsideTheFittedRange) {
  REQUIRE_CLI();
  const CliRun hot = ver("eos SAND --rho 0.4 -T 1e9");
  EXPECT_EQ(hot.code, 0) << hot.err;
  EXPECT_NE(hot.err.find("ver eos: warning: the state: T1 = 2e+09 K (gas) is outside the range "
                         "the model was fitted for (T1 <= 1e+08 K"),
            std::string::npos)
      << hot.err;
  const CliRun high = ver("hugoniot SAND --kind pte --pmax 1e4");
  EXPECT_EQ(high.code, 0) << high.err;
  const std::string above = "is outside the range the model was fitted for (p <= 60 GPa";
  ASSERT_NE(high.err.find(above), std::string::npos) << high.err;
  EXPECT_EQ(high.err.find(above), high.err.rfind(above)) << "warned twice: " << high.err;
  EXPECT_NE(high.err.find("T2 = "), std::string::npos) << high.err;  // millions of K
  // the main job's commands and the README's stay inside
  for (const char* args : {"hugoniot SAND --kind pte", "hugoniot SAND --kind solid",
                           "eos SAND --rho 0.4 -T 300", "eos SAND --rho 0.4 --energy 0.01 --pte",
                           "point SAND --uniaxial-strain --rate 1e5 --to-density 2.0 -q"}) {
    const CliRun r = ver(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << args << ": " << r.err;
  }
}

TEST(Cli, PointWarnsOnceWhereThePathLeavesTheFittedRange) {
  REQUIRE_CLI();
  // Hydrostatic compression of the sand to 5.2 g/cm3: p passes 60 GPa, then the solid
  // compression passes 1.9; each is said once (with its row), the run still succeeds.
  const CliRun r = ver("point SAND --hydrostatic --rate 1e5 --to-density 5.2 -q");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* limit : {"(p <= 60 GPa", "(rho2 / rho0s <= 1.9"}) {
    const std::string text = std::string("is outside the range the model was fitted for ") + limit;
    ASSERT_NE(r.err.find(text), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(text), r.err.rfind(text)) << "said twice: " << r.err;
  }
  EXPECT_NE(r.err.find("ver point: warning: row "), std::string::npos) << r.err;
  EXPECT_FALSE(r.out.empty());  // the rows are written
}

TEST(Cli, AnOutputThatCannotBeWrittenExitsWithFourInPointAndRun) {
  // The two subcommands that write files (the others print to stdout); the issue saw 2 and 1.
  REQUIRE_CLI();
  const CliRun point =
      ver("point SAND --uniaxial-strain --rate 1e5 --to-density 1.0 -q -o /nonexistent/p.csv");
  EXPECT_EQ(point.code, 4) << point.err;
  EXPECT_NE(point.err.find("cannot write '/nonexistent/p.csv'"), std::string::npos) << point.err;
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "cli_a_file";
  std::ofstream(file) << "not a folder\n";
  const CliRun run =
      ver("run " VER_DATA_DIR "/decks/sod.in --cells 20 --quiet --out " + (file / "run").string());
  EXPECT_EQ(run.code, 4) << run.out << run.err;
  EXPECT_NE((run.out + run.err).find("cannot create the output folder"), std::string::npos)
      << run.out << run.err;
}

TEST(Cli, VpDataAfterEverySubcommand) {
  // run and shock: tests/test_hydro_cli.cpp (VpDataAfterTheSubcommand).
  REQUIRE_CLI();
  const std::string vp = VER_DATA_DIR "/VP_data";
  for (const char* command :
       {"params SAND", "eos SAND --rho 0.4 -T 300", "hugoniot SAND --kind pte --points 3",
        "point SAND --uniaxial-strain --rate 1e5 --to-density 0.5 -q"}) {
    SCOPED_TRACE(command);
    EXPECT_EQ(ver_raw(fmt::format("{} --vp-data '{}'", command, vp)).code, 0);
    const CliRun missing = ver_raw(fmt::format("{} --vp-data /nonexistent/VP_data", command));
    EXPECT_EQ(missing.code, 1) << missing.err;  // the file after the subcommand is the one read
    EXPECT_NE(missing.err.find("/nonexistent/VP_data"), std::string::npos) << missing.err;
    EXPECT_EQ(ver_raw(fmt::format("--vp-data '{}' {} --vp-data '{}'", vp, command, vp)).code, 2);
  }
}

TEST(Cli, HelpListsTheExitCodes) {
  REQUIRE_CLI();
  const CliRun run = ver("--help");
  EXPECT_EQ(run.code, 0);
  for (const char* text : {"--version", "Exit codes: 0 success", "2 bad command line",
                           "4 output error", "5 interrupted by SIGINT/SIGTERM"})
    EXPECT_NE(run.out.find(text), std::string::npos) << text << "\n" << run.out;
}

/// The command lines of README.md's indented code blocks that call the built tool or
/// tools/plot_run.py, their trailing "# comment" removed, in file order.
std::vector<std::string> readme_commands() {
  std::ifstream in(VER_SOURCE_DIR "/README.md");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("    ", 0) != 0) continue;
    std::string cmd = line.substr(line.find_first_not_of(' '));
    if (cmd.rfind("build/release/ver ", 0) != 0 &&
        cmd.rfind("/usr/bin/python3 tools/plot_run.py", 0) != 0)
      continue;
    if (const auto hash = cmd.find("  #"); hash != std::string::npos) cmd.resize(hash);
    while (!cmd.empty() && cmd.back() == ' ') cmd.pop_back();
    out.push_back(cmd);
  }
  return out;
}

TEST(Readme, EveryCommandRuns) {
  // Each command as written, in a scratch folder holding `data` (a link to the project's),
  // with build/release/ver standing for this build's tool and tools/ for the project's.
  REQUIRE_CLI();
  const std::vector<std::string> commands = readme_commands();
  ASSERT_GE(commands.size(), 9u);
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "readme";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_directory_symlink(VER_DATA_DIR, dir / "data");
  for (std::string cmd : commands) {
    SCOPED_TRACE(cmd);
    const std::string tool = "build/release/ver ";
    if (cmd.rfind(tool, 0) == 0)
      cmd = fmt::format("'{}' {}", VER_CLI_PATH, cmd.substr(tool.size()));
    const std::string tools = "tools/plot_run.py";
    if (const auto at = cmd.find(tools); at != std::string::npos)
      cmd.replace(at, tools.size(), VER_SOURCE_DIR "/tools/plot_run.py");
    const std::string shell = fmt::format("cd '{}' && ( {} ) > /dev/null 2>&1", dir.string(), cmd);
    const int status = std::system(shell.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  }
  EXPECT_GT(std::filesystem::file_size(dir / "point.csv"), 1000u);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "run_plate_5kms" / "run.png"));
}

}  // namespace
