// Tests of the VP_data validator (ep_module/vp_data.hpp, bounds in docs/vp_data.md): every
// bounded key rejects an out-of-range value with one diagnostic on its line, and the reader
// keeps all or nothing of a file under random bytes and mutations of the shipped file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/units.hpp"
#include "ep_module/vp_data.hpp"
#include "tests/test_vp_data_support.hpp"

namespace {

using namespace vp_test;

// ---- validation --------------------------------------------------------------------------

/// Parses SAND with one value replaced: exactly one diagnostic on `key`, at the line of
/// `key` in the one-key-per-line row, whose message contains every part.
void expect_invalid(const std::string& changed, const std::string& value, Key key,
                    const std::vector<std::string>& parts) {
  SCOPED_TRACE(changed + " = " + value);
  expect_one_error(parse(row("SAND", with(sand_pairs(), changed, value))), line_of(key),
                   std::string(ver::info(key).name), parts);
}

TEST(VpDataValidation, NonPositiveDensities) {
  expect_invalid("RHO", "0", Key::RHO, {"(0, inf) g/cm3", "value 0 g/cm3"});
  expect_invalid("RHO", "-0.4", Key::RHO, {"(0, inf) g/cm3"});
  expect_invalid("RHOS", "0", Key::RHOS, {"(0, inf) g/cm3"});
  expect_invalid("RHOS", "-2.65", Key::RHOS, {"(0, inf) g/cm3"});
}

TEST(VpDataValidation, PorousDensityBelowSolidDensity) {
  expect_invalid("RHO", "2.65", Key::RHO,
                 {"RHO = 2.65 g/cm3 (line 2)", "RHOS = 2.65 g/cm3 (line 5)", "rho0g < RHO < RHOS"});
  expect_invalid("RHO", "3", Key::RHO, {"RHO = 3 g/cm3", "RHOS = 2.65 g/cm3"});
  expect_invalid("RHOS", "0.3", Key::RHO, {"RHO = 0.4 g/cm3", "RHOS = 0.3 g/cm3"});
}

TEST(VpDataValidation, PorousDensityAboveGasDensity) {
  // rho0g = 1.4 * 1e-4 / 0.34^2 = 0.00121107... g/cm3
  expect_invalid("RHO", "0.001", Key::RHO, {"rho0g = GAMG*PRS0/C0G^2 = 0.00121107", "(0, 1)"});
  expect_invalid("RHO", "0.0012", Key::RHO, {"RHO = 0.0012 g/cm3", "rho0g"});
  expect_invalid("PRS0", "1", Key::RHO, {"rho0g", "12.11"});
  expect_invalid("C0G", "1e-200", Key::C0G, {"rho0g = GAMG*PRS0/C0G^2 = inf", "positive finite"});
  EXPECT_TRUE(parse(row("SAND", with(sand_pairs(), "RHO", "0.0013"))).ok());
}

TEST(VpDataValidation, GasExponentAboveOne) {
  expect_invalid("GAMG", "1", Key::GAMG, {"(1, inf)"});
  expect_invalid("GAMG", "0.5", Key::GAMG, {"(1, inf)"});
}

TEST(VpDataValidation, StartingConcentrationInUnitInterval) {
  expect_invalid("TET00", "1", Key::TET00, {"[0, 1)"});
  expect_invalid("TET00", "-0.1", Key::TET00, {"[0, 1)"});
  EXPECT_TRUE(parse(row("SAND", with(sand_pairs(), "TET00", "0"))).ok());
}

TEST(VpDataValidation, StrainRatesDistinctAndRepresentable) {
  expect_invalid("LGEP2", "-2", Key::LGEP2, {"LGEP2 = -2", "LGEP1 = -2", "LGEP2 != LGEP1"});
  expect_invalid("LGEP1", "31", Key::LGEP1, {"[-30, 30] log10(1/s)"});
  expect_invalid("LGEP2", "-400", Key::LGEP2, {"[-30, 30]"});
}

TEST(VpDataValidation, NonPositiveYield) {
  expect_invalid("Y1C", "0", Key::Y1C, {"(0, inf) GPa"});
  expect_invalid("Y2C", "-0.4", Key::Y2C, {"(0, inf) GPa"});
  expect_invalid("Y2T", "0", Key::Y2T, {"(0, inf) GPa when Y1T > 0"});
  expect_invalid("Y2T", "-1", Key::Y2T, {"(0, inf) GPa when Y1T > 0"});
}

TEST(VpDataValidation, YieldsMustGrowWithRate) {
  expect_invalid("Y2C", "0.2", Key::Y2C, {"Y1C = 0.2 GPa (line 15)", "Y2C > Y1C"});
  expect_invalid("Y2C", "0.1", Key::Y2C, {"Y2C = 0.1 GPa (line 16)"});
  expect_invalid("Y2T", "0.1", Key::Y2T, {"Y2T > Y1T when LGEP2 > LGEP1"});
  // rates swapped: both pairs now fall with rate
  auto kv = with(with(sand_pairs(), "LGEP1", "3"), "LGEP2", "-2");
  const VpData d = parse(row("SAND", kv));
  ASSERT_EQ(d.errors.size(), 2u) << ver::format_all(d.errors);
  EXPECT_EQ(d.errors[0].key, "Y2C");
  EXPECT_EQ(d.errors[1].key, "Y2T");
  EXPECT_EQ(d.errors[1].line, line_of(Key::Y2T));
  // falling rate with equal yields
  const VpData flat = parse(row("SAND", with(with(kv, "Y1C", "0.3"), "Y2C", "0.3")));
  ASSERT_GE(flat.errors.size(), 1u);
  EXPECT_EQ(flat.errors[0].key, "Y2C");
  EXPECT_TRUE(contains(flat.errors[0].message, "Y2C < Y1C when LGEP2 < LGEP1"));
  // rates and yields swapped together: valid
  kv = with(with(with(with(kv, "Y1C", "0.4"), "Y2C", "0.2"), "Y1T", "0.4"), "Y2T", "0.2");
  EXPECT_TRUE(parse(row("SAND", kv)).ok());
}

TEST(VpDataValidation, TensileYieldZeroIsInvalid) {
  expect_invalid("Y1T", "0", Key::Y1T, {"tension = compression", "(-inf, 0)", "(0, inf) GPa"});
}

TEST(VpDataValidation, NegativeTensileYieldIgnoresY2T) {
  for (const char* y2t : {"0", "-5", "0.1", "0.4"}) {
    auto kv = with(with(sand_pairs(), "Y1T", "-1"), "Y2T", y2t);
    EXPECT_TRUE(parse(row("SAND", kv)).ok()) << y2t;
  }
}

// Every key's own bound is enforced: one diagnostic on that key and its line.
TEST(VpDataValidation, EveryBoundedKeyRejectsAnOutOfRangeValue) {
  for (const ver::KeyInfo& k : ver::kKeys) {
    std::string bad;
    switch (k.bound) {
      case ver::Bound::kPositive:
        bad = "0";
        break;
      case ver::Bound::kNonNegative:
        bad = "-1";
        break;
      case ver::Bound::kAboveOne:
        bad = "1";
        break;
      case ver::Bound::kUnitInterval:
        bad = "1";
        break;
      case ver::Bound::kTensileYield:
        bad = "0";
        break;
      case ver::Bound::kFinite:
        bad = k.key == Key::BET ? "" : "1e3";  // LGEP: |LGEP| <= 30
        break;
    }
    if (bad.empty()) continue;
    expect_invalid(std::string(k.name), bad, k.key, {"allowed range"});
  }
}

TEST(VpDataValidation, ValidateUsesTheRecordsKeyLines) {
  const VpData d = ver::read_vp_data(kShipped);
  ASSERT_TRUE(d.ok());
  ver::MaterialRecord r = d.materials[0];
  r.file = "deck";
  for (std::size_t i = 0; i < ver::kKeyCount; ++i) r.key_line[i] = 100 + static_cast<int>(i);
  EXPECT_TRUE(ver::validate(r).empty());
  r.input[Key::TET00] = 1.0;
  r.input[Key::BET] = std::nan("");
  const auto errors = ver::validate(r);
  ASSERT_EQ(errors.size(), 2u) << ver::format_all(errors);
  EXPECT_EQ(errors[0].key, "BET");
  EXPECT_EQ(errors[0].line, 100 + static_cast<int>(ver::index(Key::BET)));
  EXPECT_TRUE(contains(errors[0].message, "(-inf, inf)"));
  EXPECT_EQ(errors[1].key, "TET00");
  EXPECT_EQ(errors[1].file, "deck");
  EXPECT_EQ(errors[1].line, 100 + static_cast<int>(ver::index(Key::TET00)));
}

// ---- robustness --------------------------------------------------------------------------

int count_lines(std::string_view text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
}

void expect_all_or_nothing(const std::string& text) {
  const VpData d = ver::parse_vp_data(text, "fuzz");
  ASSERT_NE(d.materials.empty(), d.errors.empty()) << ver::format_all(d.errors);
  for (const ver::Diagnostic& e : d.errors) {
    ASSERT_EQ(e.file, "fuzz");
    ASSERT_GE(e.line, 0);
    ASSERT_LE(e.line, count_lines(text));
    ASSERT_FALSE(e.message.empty());
  }
  for (const ver::MaterialRecord& m : d.materials) {
    ASSERT_FALSE(m.name.empty());
    ASSERT_TRUE(ver::validate(m).empty());
  }
}

TEST(VpDataRobustness, RandomBytes) {
  std::mt19937 rng(20240601u);
  std::uniform_int_distribution<int> length(0, 512);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string alphabet = "SAND RHO=0.4 C0G cog,\t\n\n  #!*$\"d.e-+1234567890";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (int i = 0; i < 20000; ++i) {
    std::string text(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : text) {
      c = i % 2 == 0 ? static_cast<char>(byte(rng)) : alphabet[pick(rng)];
    }
    expect_all_or_nothing(text);
    if (HasFatalFailure()) return;
  }
}

TEST(VpDataRobustness, MutationsOfTheShippedFile) {
  const std::string shipped = read_all(kShipped);
  ASSERT_FALSE(shipped.empty());
  std::mt19937 rng(12345u);
  std::uniform_int_distribution<std::size_t> position(0, shipped.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::string> lines;
  for (std::size_t b = 0, e; b < shipped.size(); b = e + 1) {
    e = std::min(shipped.find('\n', b), shipped.size());
    lines.push_back(shipped.substr(b, e - b + 1));
  }
  std::uniform_int_distribution<std::size_t> line(0, lines.size() - 1);
  for (int i = 0; i < 6000; ++i) {
    std::string text;
    switch (i % 3) {
      case 0:
        text = shipped;
        for (int flips = 1 + i % 4; flips > 0; --flips) {
          text[position(rng)] = static_cast<char>(byte(rng));
        }
        break;
      case 1:
        text = shipped.substr(0, position(rng));
        break;
      default: {
        const std::size_t dup = line(rng);
        for (std::size_t k = 0; k < lines.size(); ++k) {
          text += lines[k];
          if (k == dup) text += lines[k];
        }
      }
    }
    expect_all_or_nothing(text);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
