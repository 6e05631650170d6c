// Deck syntax of the P-alpha comparator (`mat<N> palpha ROW PE= PS= N= CE= [R0=]`,
// `matep N VM NAME [G0= Y0=]`) and its errors: each names the file, the line and the keyword.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/materials/p_alpha_material.hpp"
#include "test_hydro_support.hpp"

namespace {

using ver::hydro::DeckError;

/// A deck with the eos line `eos_line` (line 7), the epdata line `ep_line` (line 10, may be
/// empty) and the sand package's density.
std::string deck(const std::string& eos_line, const std::string& ep_line = "",
                 const std::string& density = "0.4", const std::string& left = "wall") {
  return fmt::format(
      "control\n"                                // 1
      " tstop = 1e-6  mode = lagrangian\n"       // 2
      "endcontrol\n"                             // 3
      "mesh\n x0 = 0.0  x1 = 1.0  cells = 10\n"  // 4, 5
      "endmesh\n"                                // 6
      "eos\n{}\n mat3 mgrun copper\nendeos\n"    // 7 .. 10 (the palpha line is 8)
      "epdata\n{}\nendepdata\n"                  // 11 .. 13 (the matep line is 12)
      "diatom\n package sand\n  material 2  x 0.0 1.0  density {}\n endpackage\nenddiatom\n"
      "boundary\n left {}\n right free\nendboundary\n",
      eos_line.empty() ? "" : eos_line, ep_line, density, left);
}

std::string error_of(const std::string& text) {
  try {
    ver::test::make(text);
  } catch (const DeckError& e) {
    return e.what();
  }
  return "";
}

const std::string kGood = " mat2 palpha SAND PE = 1e7 PS = 1.25e10 N = 2 CE = 2e5";

TEST(HydroPAlphaDeck, AGoodDeckBuildsTheMaterial) {
  ver::hydro::Hydro h = ver::test::make(deck(kGood, " matep 2 VM sand Y0 = 1e8"));
  ASSERT_EQ(h.materials.size(), 2u);
  const auto& m = h.materials[0];
  EXPECT_EQ(m.name, "sand");
  const ver::hydro::PAlphaMaterial* pa = ver::hydro::p_alpha_of(*m.model);
  ASSERT_NE(pa, nullptr);
  EXPECT_DOUBLE_EQ(pa->model.alpha0(), 2.65 / 0.4);  // R0 from the row's RHO
  EXPECT_DOUBLE_EQ(pa->strength.y0(), 1e8);
  ASSERT_EQ(m.nxv(), 1);
  EXPECT_EQ(m.vars[0].key, "PHIS");
  const auto& f = h.state.mats[0];
  EXPECT_DOUBLE_EQ(f.xv[0], 0.4 / 2.65);
  EXPECT_NEAR(f.p[0], 1e6 * 0.4 / 2.65, 1e-9 * f.p[0]);  // p0 / alpha0
  EXPECT_NEAR(f.T[0] * 11604.51812, 293.0, 1e-9);
}

TEST(HydroPAlphaDeck, TheShippedSeriesDecksBuild) {
  for (const char* u : {"0p5", "1", "3", "5", "7", "9"}) {
    const std::string path = ver::test::kDeckDir + "/palpha_plate_" + u + "kms.in";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::stringstream text;
    text << in.rdbuf();
    const ver::hydro::Hydro h = ver::test::make(text.str(), path);
    ASSERT_EQ(h.materials.size(), 2u) << path;
    const ver::hydro::PAlphaMaterial* pa = ver::hydro::p_alpha_of(*h.materials[1].model);
    ASSERT_NE(pa, nullptr) << path;
    EXPECT_GT(pa->strength.g0(), 0.0) << path;  // the VM line
    EXPECT_EQ(h.deck.control.mode, ver::hydro::Mode::kEulerian) << path;
  }
}

TEST(HydroPAlphaDeck, ErrorsNameFileLineAndKey) {
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {deck(" mat2 palpha SAND PE = 1e7 N = 2 CE = 2e5"), "test.in:8: keyword 'palpha'"},
      {deck(" mat2 palpha SAND PE = 1e7 N = 2 CE = 2e5"), "needs PE=, PS= and CE="},
      {deck(" mat2 palpha SAND PE = 1e9 PS = 1e8 N = 2 CE = 2e5"), "test.in:8: keyword 'PS'"},
      {deck(" mat2 palpha SAND PE = -1 PS = 1e8 N = 2 CE = 2e5"), "test.in:8: keyword 'PE'"},
      {deck(" mat2 palpha SAND PE = 1e7 PS = 1e10 N = 0 CE = 2e5"), "test.in:8: keyword 'N'"},
      {deck(" mat2 palpha SAND PE = 1e7 PS = 1e10 N = 2 CE = 2e5 FOO = 1"), "keyword 'FOO'"},
      {deck(" mat2 palpha SAND PE = 1e7 PS = 1e10 N = 2 CE = 9e5"), "CE = 900000"},
      {deck(" mat2 palpha SAND PE = 1e7 PS = 1e10 N = 2 CE = 2e5 R0 = 3.0"), "R0 = 3"},
      {deck(" mat2 palpha NOSUCHROW PE = 1e7 PS = 1e10 N = 2 CE = 2e5"), "row 'NOSUCHROW'"},
      {deck(" mat2 palpha SAND PE = 1e3 PS = 1e10 N = 2 CE = 2e5"), "initial pressure"},
      {deck(" mat2 palpha SAND PE = 1e7 PS = 1.25e10 N = 2 CE = 3e4"), "raise CE"},
      {deck(kGood, " matep 2 sg copper"), "test.in:12: keyword 'matep'"},
      {deck(kGood, " matep 3 VM copper"), "palpha eos line"},
      {deck(kGood, " matep 2 VM sand Y0 = -1"), "test.in:12: keyword 'Y0'"},
      {deck(kGood, "", "0.5"), "differs from the P-alpha material's R0 = 0.4"},
      {deck(kGood, "", "0.4", "inflow material 2 density 0.4 velocity 1e4"),
       "an inflow of a P-alpha material is not supported"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_NE(msg.find(c.expect), std::string::npos)
        << "expected '" << c.expect << "' in '" << msg << "'";
  }
}

}  // namespace
