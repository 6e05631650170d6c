// The deck reader reports every error it can find in one pass (up to a cap): several errors in
// one block and across blocks, each with its file, line and keyword; no error that follows from
// an earlier one; the cap; and the shipped decks still read cleanly.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/deck_parser.hpp"
#include "driver_stub/hydro/input/deck_resolved.hpp"

namespace {

using ver::hydro::DeckError;
using ver::hydro::parse_deck;

// Line numbers matter: the expected messages name them.
const std::string kClean = R"(title Copper on sand
control
  tstop = 2.0e-5  cfl = 0.4
  mode = eulerian
endcontrol
mesh
  x0 = 0.0 x1 = 6.0 cells = 120
endmesh
eos
mat1 mgrun copper
mat2 ve pmma R0=0.4 T0=0.00121107266 CV=2.65
endeos
epdata
vpdata ../VP_data
matep 1 sg copper
matep 2 VER SAND RHO = 0.4
endepdata
diatom
  package flyer
    material 1  x 0.0 2.5  density 8.93  velocity 1.0e5
  endpackage
  package sand
    material 2  x 2.5 6.0  density 0.4
  endpackage
enddiatom
)";

/// The lines of the DeckError thrown by parsing `text` (empty when none is thrown).
std::vector<std::string> errors_of(const std::string& text) {
  std::vector<std::string> lines;
  try {
    parse_deck(text, "bad.in");
  } catch (const DeckError& e) {
    std::istringstream in(e.what());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  return lines;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  return all;
}

TEST(HydroDeckErrors, CleanDeckHasNone) {
  EXPECT_TRUE(errors_of(kClean).empty());
}

TEST(HydroDeckErrors, EveryErrorInOneBlockAndAcrossBlocks) {
  std::string text = kClean;
  // control: a bad value, an unknown key (with its value), a value out of range, a repeated key
  text = replaced(text, "  tstop = 2.0e-5  cfl = 0.4\n  mode = eulerian\n",
                  "  tstop = 2.0e-5  cfl = fast  dt = 3\n  mode = ale  qlin = 7\n  tstop = 1\n");
  // mesh: two required keys missing, one bad integer
  text = replaced(text, "x0 = 0.0 x1 = 6.0 cells = 120", "x1 = 6.0");
  // eos: two bad keys on one line; epdata: a bad VP_data key and a repeated matep
  text = replaced(text, "R0=0.4 T0=0.00121107266", "R0=-0.4 T0=abc");
  text = replaced(text, "RHO = 0.4", "RHO = 0.4 RHOX = 1\nmatep 1 sg copper");
  // diatom: one error in each package
  text = replaced(text, "density 8.93", "density 0");
  text = replaced(text, "density 0.4\n", "density 0.4 colour red\n");
  const std::vector<std::string> got = errors_of(text);
  const std::vector<std::string> want = {
      "bad.in:3: keyword 'cfl': 'fast' is not a finite number",
      "bad.in:3: keyword 'dt': unknown in block 'control'",
      "bad.in:4: keyword 'mode': 'ale' is not a mode",
      "bad.in:4: keyword 'qlin': 7 is outside the allowed range [0, 2]",
      "bad.in:5: keyword 'tstop': given twice in block 'control'",
      "bad.in:7: keyword 'x0': required in block 'mesh'",
      "bad.in:7: keyword 'cells': required in block 'mesh'",
      "bad.in:12: keyword 'R0': -0.4 is outside the allowed range (0, inf)",
      "bad.in:12: keyword 'T0': 'abc' is not a finite number",
      "bad.in:17: keyword 'RHOX': unknown in block 'epdata (VER)'",
      "bad.in:18: keyword 'matep': matep 1 is already given at line 16",
      "bad.in:22: keyword 'density': 0 is outside the allowed range (0, inf)",
      "bad.in:25: keyword 'colour': unknown in block 'package'",
  };
  ASSERT_EQ(got.size(), want.size()) << joined(got);
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_EQ(got[i].rfind(want[i], 0), 0u) << "error " << i << ": " << got[i];
}

TEST(HydroDeckErrors, DependentErrorsDoNotCascade) {
  // The sand's eos line fails: the package naming material 2 and the matep 2 VER line are not
  // reported again (the rules between blocks read only clean blocks), and a bad key of the ve
  // line does not also give "needs R0=, T0= and CV=" nor the ordering rule.
  const std::string text = replaced(kClean, "T0=0.00121107266", "T0=-1");
  const std::vector<std::string> got = errors_of(text);
  ASSERT_EQ(got.size(), 1u) << joined(got);
  EXPECT_EQ(got[0], "bad.in:11: keyword 'T0': -1 is outside the allowed range (0, inf)");
  // A bad mesh bound is not followed by "x1 must be greater than x0".
  const std::vector<std::string> mesh = errors_of(replaced(kClean, "x0 = 0.0", "x0 = zero"));
  ASSERT_EQ(mesh.size(), 1u) << joined(mesh);
  EXPECT_EQ(mesh[0], "bad.in:7: keyword 'x0': 'zero' is not a finite number");
}

TEST(HydroDeckErrors, RulesBetweenCleanBlocksAreAllReported) {
  std::string text = replaced(kClean, "material 1  x", "material 7  x");
  text = replaced(text, "material 2  x 2.5 6.0  density 0.4",
                  "material 2  x 2.5 6.0  density 0.4 pressure 1");
  const std::vector<std::string> got = errors_of(text);
  ASSERT_EQ(got.size(), 2u) << joined(got);
  EXPECT_EQ(got[0],
            "bad.in:19: keyword 'material': package 'flyer': material 7 has no line in the eos "
            "block");
  EXPECT_NE(got[1].find("bad.in:22: keyword 'pressure': package 'sand': a VER material"),
            std::string::npos)
      << got[1];
}

TEST(HydroDeckErrors, UnclosedAndUnknownBlocksDoNotStopTheReading) {
  std::string text = replaced(kClean, "endmesh\n", "");
  text = replaced(text, "diatom\n", "colours\n  red\ndiatom\n");
  text = replaced(text, "cfl = 0.4", "cfl = 2");
  const std::vector<std::string> got = errors_of(text);
  ASSERT_EQ(got.size(), 3u) << joined(got);
  EXPECT_EQ(got[0].rfind("bad.in:8: keyword 'eos': block 'mesh' opened at line 6 is not closed", 0),
            0u)
      << got[0];
  EXPECT_EQ(got[1].rfind("bad.in:17: keyword 'colours': not a block keyword", 0), 0u) << got[1];
  EXPECT_EQ(got[2].rfind("bad.in:3: keyword 'cfl': 2 is outside", 0), 0u) << got[2];
}

TEST(HydroDeckErrors, TheCapStopsTheReadingAndSaysSo) {
  std::string keys;
  for (int i = 0; i < 30; ++i) keys += "  nokey" + std::to_string(i) + " = 1\n";
  const std::vector<std::string> got =
      errors_of(replaced(kClean, "  mode = eulerian\n", "  mode = eulerian\n" + keys));
  ASSERT_EQ(got.size(), ver::hydro::DeckErrors::kCap + 1) << joined(got);
  for (std::size_t i = 0; i < ver::hydro::DeckErrors::kCap; ++i)
    EXPECT_EQ(got[i].rfind("bad.in:" + std::to_string(5 + i) + ": keyword 'nokey" +
                               std::to_string(i) + "': unknown in block 'control'",
                           0),
              0u)
        << got[i];
  EXPECT_EQ(got.back().rfind("bad.in: stopped after 20 errors (the cap)", 0), 0u) << got.back();
}

/// `text` without the "  $ default..." marks of the resolved deck.
std::string unmarked(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (const auto at = line.find("  $ default"); at != std::string::npos) line.erase(at);
    out += line + "\n";
  }
  return out;
}

TEST(HydroDeckErrors, ShippedDecksReadCleanlyAndTheirResolvedDeckIsAFixedPoint) {
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(VER_DATA_DIR "/decks")) {
    if (entry.path().extension() != ".in") continue;
    ++decks;
    const ver::hydro::Deck deck = ver::hydro::read_deck(entry.path());
    const std::string resolved = ver::hydro::resolved_deck(deck, "/data/VP_data");
    const ver::hydro::Deck again = parse_deck(resolved, entry.path().string());
    // Read back, the keys the deck left to their defaults are given: only that mark differs.
    EXPECT_EQ(unmarked(ver::hydro::resolved_deck(again, "/data/VP_data")), unmarked(resolved))
        << entry.path();
  }
  EXPECT_GE(decks, 20);
}

}  // namespace
