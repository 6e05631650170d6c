// A run a user can trust (issue 16): a reused --out folder is refused unless --force (which
// clears only run files), `ver shock` refuses a folder mixing two runs, `ver --version` prints
// what the build embedded, every output carries the run's provenance, deck_resolved.in repeats
// the run bit for bit, and a run interrupted by SIGINT resumes to the uninterrupted run's
// profiles byte for byte (but their provenance lines).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_hydro_support.hpp"

namespace {

namespace fs = std::filesystem;
using ver::test::data_lines;
using ver::test::first_line;
using ver::test::slurp;

using Result = ver::test::CliResult;

Result run(const std::string& args) {
  return ver::test::run_cli(args);
}

/// The exit code and the merged output of a shell command (the plot scripts).
Result shell(const std::string& command) {
  Result r{0, ""};
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path dir(const std::string& name) {
  return ver::test::fresh_dir("run_folder_", name);
}

/// n lowercase hexadecimal digits (std::regex here trips GCC 12's -Wmaybe-uninitialized under
/// the sanitizer build).
bool is_hex(const std::string& s, std::size_t n) {
  return s.size() == n && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

/// "(commit C)" in text, with C twelve hex digits (optionally "-dirty") or "unknown".
bool names_a_commit(const std::string& text) {
  const std::string head = "(commit ";
  const std::size_t at = text.find(head);
  if (at == std::string::npos) return false;
  const std::size_t end = text.find(')', at);
  if (end == std::string::npos) return false;
  std::string c = text.substr(at + head.size(), end - at - head.size());
  if (c == "unknown") return true;
  if (c.size() > 6 && c.compare(c.size() - 6, 6, "-dirty") == 0) c.resize(c.size() - 6);
  return is_hex(c, 12);
}

const std::string kSod = VER_DATA_DIR "/decks/sod.in";
const std::string kSand = VER_DATA_DIR "/decks/plate_9kms.in";

nlohmann::json summary(const fs::path& d) {
  return nlohmann::json::parse(slurp(d / "summary.json"));
}

/// Every profile and tracer of `a` has a twin in `b` with the same first line and data.
int expect_same_outputs(const fs::path& a, const fs::path& b) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("profile_", 0) != 0 && name.rfind("tracer_", 0) != 0) continue;
    ++files;
    const std::string x = slurp(e.path()), y = slurp(b / name);
    EXPECT_EQ(first_line(x), first_line(y)) << name;
    EXPECT_EQ(data_lines(x), data_lines(y)) << name;
  }
  return files;
}

TEST(RunFolder, ReuseIsRefusedAndForceClearsOnlyRunFiles) {
  const fs::path d = dir("reuse");
  ASSERT_EQ(run("run " + kSod + " --out " + d.string() + " --cells 40 --quiet").code, 0);
  const std::string id = summary(d)["run_id"];
  const Result again = run("run " + kSod + " --out " + d.string() + " --cells 60 --quiet");
  EXPECT_EQ(again.code, 4) << again.out;
  EXPECT_NE(again.out.find("holds the files of another run"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find(id), std::string::npos) << again.out;
  EXPECT_EQ(summary(d)["run_id"], id);  // nothing touched
  std::ofstream(d / "notes.txt") << "mine\n";
  std::ofstream(d / "profile_0009.csv") << "# t = 1 s, an old run's profile\n";
  const Result forced = run("run " + kSod + " --out " + d.string() + " --cells 60 --quiet --force");
  ASSERT_EQ(forced.code, 0) << forced.out;
  EXPECT_NE(summary(d)["run_id"], id);
  EXPECT_FALSE(fs::exists(d / "profile_0009.csv"));
  EXPECT_EQ(slurp(d / "notes.txt"), "mine\n");  // not a run file: kept
}

TEST(RunFolder, ShockAndThePlotRefuseAFolderMixingTwoRuns) {
  const fs::path a = dir("mixed_a"), b = dir("mixed_b");
  ASSERT_EQ(run("run " + kSand + " --out " + a.string() + " --cells 100 --quiet").code, 0);
  ASSERT_EQ(run("run " + kSand + " --out " + b.string() + " --cells 120 --quiet").code, 0);
  EXPECT_EQ(run("shock " + a.string()).code, 0);
  fs::copy_file(b / "profile_0002.csv", a / "profile_0002.csv",
                fs::copy_options::overwrite_existing);
  const Result mixed = run("shock " + a.string());
  EXPECT_EQ(mixed.code, 1) << mixed.out;
  EXPECT_NE(
      mixed.out.find("profile_0002.csv: belongs to run " + summary(b)["run_id"].get<std::string>()),
      std::string::npos)
      << mixed.out;
  EXPECT_NE(mixed.out.find("mixes two runs"), std::string::npos) << mixed.out;
  // The plot script checks the same way (tools/run_folder.py, which plot_series.py shares):
  // refused, nothing drawn.
  const Result plot = shell(fmt::format("/usr/bin/python3 {}/tools/plot_run.py {} --out {}",
                                        VER_SOURCE_DIR, a.string(), (a / "mixed.png").string()));
  EXPECT_EQ(plot.code, 1) << plot.out;
  EXPECT_NE(
      plot.out.find("profile_0002.csv: belongs to run " + summary(b)["run_id"].get<std::string>()),
      std::string::npos)
      << plot.out;
  EXPECT_FALSE(fs::exists(a / "mixed.png"));
  // a folder of one run is drawn, the phase temperatures of the sand with it
  const Result drawn = shell(fmt::format("/usr/bin/python3 {}/tools/plot_run.py {} --out {}",
                                         VER_SOURCE_DIR, b.string(), (b / "run.png").string()));
  ASSERT_EQ(drawn.code, 0) << drawn.out;
  EXPECT_NE(drawn.out.find("(phase temperatures T1, T2 of sand)"), std::string::npos) << drawn.out;
  EXPECT_TRUE(fs::exists(b / "run.png"));
  EXPECT_GT(fs::file_size(b / "run.png"), 10000u);
  fs::remove(b / "summary.json");
  const Result none = run("shock " + b.string());
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.out.find("no summary.json"), std::string::npos) << none.out;
}

TEST(RunFolder, VersionPrintsWhatTheBuildEmbedded) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("ver " VER_PROJECT_VERSION " (commit ", 0), 0u) << r.out;
  EXPECT_TRUE(names_a_commit(r.out)) << r.out;
  // the summary of a run names the same version and commit
  const fs::path d = dir("version");
  ASSERT_EQ(run("run " + kSod + " --out " + d.string() + " --cells 20 --quiet").code, 0);
  const nlohmann::json p = summary(d)["provenance"];
  EXPECT_NE(r.out.find("(commit " + p["commit"].get<std::string>() + ")"), std::string::npos);
  EXPECT_EQ(p["version"], VER_PROJECT_VERSION);
}

TEST(RunFolder, ProvenanceInEveryOutputAndTheResolvedDeckRepeatsTheRun) {
  const fs::path a = dir("prov_a"), b = dir("prov_b");
  ASSERT_EQ(
      run("run " + kSand + " --out " + a.string() + " --cells 60 --mode lagrangian --quiet").code,
      0);
  const nlohmann::json s = summary(a);
  const std::string id = s["run_id"];
  EXPECT_TRUE(is_hex(id, 16)) << id;
  const nlohmann::json& p = s["provenance"];
  EXPECT_NE(p["command_line"].get<std::string>().find("--cells 60 --mode lagrangian"),
            std::string::npos);
  EXPECT_NE(p["vp_data"].get<std::string>().find("VP_data"), std::string::npos);
  ASSERT_EQ(p["vp_rows"].size(), 1u);
  EXPECT_EQ(p["vp_rows"][0]["name"], "SAND");
  EXPECT_TRUE(is_hex(p["vp_rows"][0]["fnv1a"].get<std::string>(), 16));
  bool defaulted = false, overridden = false;
  for (const auto& line : s["deck_resolved"]) {
    const std::string l = line;
    defaulted = defaulted || l == "  dtgrowth = 1.1  $ default";
    overridden = overridden || l == "  mode = lagrangian";  // --mode applied
  }
  EXPECT_TRUE(defaulted);
  EXPECT_TRUE(overridden);
  int heads = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".csv") continue;
    const std::string text = slurp(e.path());
    EXPECT_NE(text.find("\n# run_id " + id + "; ver "), std::string::npos) << name;
    EXPECT_NE(text.find("\n# vp_data: "), std::string::npos) << name;
    EXPECT_NE(text.find("\n# deck|   x0 = 0  x1 = 4  cells = 60\n"), std::string::npos) << name;
    ++heads;
  }
  EXPECT_GE(heads, 6);
  ASSERT_TRUE(fs::exists(a / "deck_resolved.in"));
  const Result again =
      run("run " + (a / "deck_resolved.in").string() + " --out " + b.string() + " --quiet");
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_GE(expect_same_outputs(a, b), 6);
  const auto physics = [](const fs::path& d) {  // the summary but its clock, ids and deck name
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(ver::test::without_clock(slurp(d)));
    j.erase("deck");
    return j.dump(2);
  };
  EXPECT_EQ(physics(a / "summary.json"), physics(b / "summary.json"));
}

/// A deck of one cheap run with a progress line every cycle (the interrupt test's clock).
fs::path interrupt_deck(const fs::path& d) {
  fs::create_directories(d);
  const fs::path deck = d / "sod_progress.in";
  std::string text = slurp(kSod);
  text.replace(text.find("progress = 50"), 13, "progress = 1  edit = 0.04");
  text.replace(text.find("cells = 200"), 11, "cells = 300");
  std::ofstream(deck) << text;
  return deck;
}

std::pair<int, std::string> interrupted_run(const fs::path& deck, const fs::path& out, int signal) {
  return ver::test::interrupted_cli({"run", deck.string(), "--out", out.string(), "--no-bar"},
                                    signal);
}

TEST(RunFolder, SigintWritesADumpAndTheResumedRunEqualsTheUninterruptedOne) {
  const fs::path d = dir("sigint");
  const fs::path deck = interrupt_deck(d);
  const fs::path whole = d / "whole", cut = d / "cut";
  ASSERT_EQ(run("run " + deck.string() + " --out " + whole.string() + " --quiet").code, 0);
  const long cycles = summary(whole)["cycles"];
  ASSERT_GT(cycles, 300);

  const auto [code, log] = interrupted_run(deck, cut, SIGINT);
  EXPECT_EQ(code, 5) << log;
  EXPECT_NE(log.find("interrupted by signal 2"), std::string::npos) << log;

  const nlohmann::json s = summary(cut);
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_LT(s["cycles"].get<long>(), cycles);
  const fs::path dump = s["resume_dump"].get<std::string>();
  ASSERT_TRUE(fs::exists(dump)) << dump;
  EXPECT_TRUE(fs::exists(cut / "profile_0000.csv"));
  const Result resumed = run("run " + deck.string() + " --out " + cut.string() + " --quiet " +
                             "--resume " + dump.string());
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(summary(cut)["run_id"], s["run_id"]);  // the same run, continued
  EXPECT_EQ(summary(cut)["status"], "completed");
  EXPECT_EQ(expect_same_outputs(whole, cut), 6);  // t = 0, 5 edits at 0.04 s
  EXPECT_EQ(ver::test::without_clock(slurp(whole / "summary.json")),
            ver::test::without_clock(slurp(cut / "summary.json")));
}

TEST(RunFolder, SigtermIsAnInterruptToo) {
  const fs::path d = dir("sigterm");
  const fs::path deck = interrupt_deck(d), cut = d / "cut";
  const auto [code, log] = interrupted_run(deck, cut, SIGTERM);
  EXPECT_EQ(code, 5) << log;
  EXPECT_NE(log.find("interrupted by signal 15"), std::string::npos) << log;
  const nlohmann::json s = summary(cut);
  EXPECT_EQ(s["status"], "interrupted");
  const fs::path dump = s["resume_dump"].get<std::string>();
  ASSERT_TRUE(fs::exists(dump)) << dump;
  const Result resumed = run("run " + deck.string() + " --out " + cut.string() + " --quiet " +
                             "--resume " + dump.string());
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(summary(cut)["status"], "completed");
}

TEST(RunFolder, ForcedResumeIntoAnotherRunsFolderKeepsNoneOfItsProfiles) {
  const fs::path d = dir("foreign");
  fs::create_directories(d);
  std::ofstream(d / "dumps.in") << slurp(kSod) + "edit\n  restart 20\nendedit\n";
  const std::string deck = (d / "dumps.in").string();
  ASSERT_EQ(run("run " + deck + " --out " + (d / "a").string() + " --cells 100 --quiet").code, 0);
  ASSERT_EQ(run("run " + deck + " --out " + (d / "b").string() + " --cells 100 --quiet").code, 0);
  const std::string b_id = summary(d / "b")["run_id"];
  const std::string a_id = summary(d / "a")["run_id"];
  ASSERT_NE(a_id, b_id);
  const std::string dump = (d / "b" / "restart_00000020.dump").string();
  ASSERT_TRUE(fs::exists(dump));
  const std::string resume =
      "run " + deck + " --out " + (d / "a").string() + " --cells 100 --quiet --resume " + dump;
  EXPECT_NE(run(resume).code, 0);  // refused without --force
  ASSERT_EQ(run(resume + " --force").code, 0);
  int profiles = 0;
  for (const auto& e : fs::directory_iterator(d / "a")) {
    if (e.path().extension() != ".csv") continue;
    const std::string text = slurp(e.path());
    EXPECT_NE(text.find("# run_id " + b_id + ";"), std::string::npos) << e.path();
    EXPECT_EQ(text.find(a_id), std::string::npos) << e.path();  // the other run's t = 0 is gone
    ++profiles;
  }
  EXPECT_GE(profiles, 1);  // tstop (the resumed run writes no profile before its dump)
}

TEST(RunFolder, RestartRetentionKeepsTheNewestDumps) {
  const fs::path d = dir("keep");
  fs::create_directories(d);
  std::string text = slurp(kSod);
  text += "edit\n  restart 20 keep 2\nendedit\n";
  std::ofstream(d / "keep.in") << text;
  ASSERT_EQ(run("run " + (d / "keep.in").string() + " --out " + (d / "out").string() +
                " --cells 100 --quiet")
                .code,
            0);
  std::vector<std::string> dumps;
  for (const auto& e : fs::directory_iterator(d / "out"))
    if (e.path().extension() == ".dump") dumps.push_back(e.path().filename().string());
  std::sort(dumps.begin(), dumps.end());
  ASSERT_EQ(dumps.size(), 2u);
  const long cycles = summary(d / "out")["cycles"];
  const long last = cycles / 20 * 20;
  EXPECT_EQ(dumps[1], fmt::format("restart_{:08d}.dump", last));
  EXPECT_EQ(dumps[0], fmt::format("restart_{:08d}.dump", last - 20));
}

TEST(RunFolder, RangeWarningInTheSummaryOnceAndNotForAShippedDeck) {
  const fs::path d = dir("range");
  ASSERT_EQ(run("run " + kSand + " --out " + (d / "ok").string() + " --cells 100 --quiet").code, 0);
  EXPECT_TRUE(summary(d / "ok")["range_warnings"].empty());
  std::string text = slurp(kSand);  // the 9 km/s deck at 20 km/s: p far above 60 GPa
  for (std::size_t at; (at = text.find("velocity 9.0e5")) != std::string::npos;)
    text.replace(at, 14, "velocity 2.0e6");
  text.replace(text.find("vpdata ../VP_data"), 17, "vpdata " VER_DATA_DIR "/VP_data");
  std::ofstream(d / "fast.in") << text;
  const Result r = run("run " + (d / "fast.in").string() + " --out " + (d / "fast").string() +
                       " --cells 100 --no-bar");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json w = summary(d / "fast")["range_warnings"];
  ASSERT_GE(w.size(), 1u);
  const std::string first = w[0];
  EXPECT_NE(first.find("material sand, cell "), std::string::npos) << first;
  EXPECT_NE(first.find(": p = "), std::string::npos) << first;
  const std::string limit = "(p <= 60 GPa";
  int said = 0;
  for (const auto& line : w) said += std::string(line).find(limit) != std::string::npos;
  EXPECT_EQ(said, 1);  // once, though every later edit is above it too
  EXPECT_NE(r.out.find("warning: material sand, cell "), std::string::npos);
}

TEST(RunFolder, NoRangeWarningForTheFastestShippedDecks) {
  // The 9 km/s deck of each family at its own resolution: the highest pressures and
  // temperatures of the shipped decks (the slower decks of a family stay below them; the
  // Lagrangian flyer is the same set-up in the other mode, sod.in has no VER material).
  for (const char* name : {"plate_9kms", "flyer_9kms", "palpha_plate_9kms"}) {
    const fs::path d = dir(std::string("shipped_") + name);
    const Result r =
        run(fmt::format("run {}/decks/{}.in --out {} --quiet", VER_DATA_DIR, name, d.string()));
    ASSERT_EQ(r.code, 0) << name << ": " << r.out;
    EXPECT_TRUE(summary(d)["range_warnings"].empty()) << name << ": " << summary(d).dump(1);
    EXPECT_EQ(r.out.find("warning"), std::string::npos) << name << ": " << r.out;
  }
}

TEST(RunFolder, ShockSaysWhatToChangeOnACoarseMesh) {
  const fs::path d = dir("coarse");
  // 48 cells: the shocked layer of the last profile is too coarse to hold a pure core cell
  // (with 40 or fewer the front has already left the sand; from 80 on a state is found)
  ASSERT_EQ(run("run " + kSand + " --out " + d.string() + " --cells 48 --quiet").code, 0);
  const Result r = run("shock " + d.string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("no pure cell in the layer's core"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"hint\": \"refine the mesh (ver run --cells"), std::string::npos) << r.out;
}

}  // namespace
