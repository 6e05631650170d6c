// Tests of the VP_data reader (ep_module/vp_data.hpp, format in docs/vp_data.md): the shipped
// file, the format, the errors, files and the optional keys. The validation of values and the
// robustness tests are in test_vp_data_validation.cpp.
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

// ---- the shipped file --------------------------------------------------------------------

TEST(ShippedVpData, ParsesWithoutErrors) {
  const VpData d = ver::read_vp_data(kShipped);
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  ASSERT_EQ(d.materials.size(), 4u);
  EXPECT_EQ(d.materials[0].name, "SAND");
  EXPECT_EQ(d.materials[1].name, "SAND157_RUN1");
  EXPECT_EQ(d.materials[2].name, "SAND157_RUN2");
  EXPECT_EQ(d.materials[3].name, "SAND157_RUN3");
  for (const ver::MaterialRecord& m : d.materials) {
    EXPECT_EQ(m.file, kShipped);
    EXPECT_GT(m.first_line, 0);
    for (int line : m.key_line) EXPECT_GE(line, m.first_line);
    EXPECT_TRUE(ver::validate(m).empty());
  }
}

const std::vector<std::pair<Key, double>>& sand_values() {
  static const std::vector<std::pair<Key, double>> v = {
      {Key::RHO, 0.4},     {Key::C0G, 0.34},   {Key::GAMG, 1.4},    {Key::RHOS, 2.65},
      {Key::C0S, 4.057},   {Key::B0S, 3.43},   {Key::ALF, 0.1},     {Key::BET, 1.0},
      {Key::GAMS, 0.55},   {Key::CVS, 7.5e-4}, {Key::PRS0, 1e-4},   {Key::LGEP1, -2.0},
      {Key::LGEP2, 3.0},   {Key::Y1C, 0.2},    {Key::Y2C, 0.4},     {Key::Y1T, 0.2},
      {Key::Y2T, 0.4},     {Key::AN2, 1e4},    {Key::AM2, 1e6},     {Key::TET00, 0.25},
      {Key::PCR, 1.25},    {Key::ANCR, 4.0},   {Key::PSI00, 150.0}, {Key::D0, 0.01},
      {Key::AKG, 2.5e-12}, {Key::AKS, 2e-10},  {Key::AHTS, 400.0}};
  return v;
}

TEST(ShippedVpData, SandHasTheReportValues) {
  const VpData d = ver::read_vp_data(kShipped);
  const ver::MaterialRecord* sand = d.find("SAND");
  ASSERT_NE(sand, nullptr) << ver::format_all(d.errors);
  ASSERT_EQ(sand_values().size(), ver::kKeyCount);
  for (const auto& [key, value] : sand_values()) {
    EXPECT_EQ(sand->input[key], value) << ver::info(key).name;
  }
}

TEST(ShippedVpData, FusedQuartzRowsFollowTable1) {
  const VpData d = ver::read_vp_data(kShipped);
  const ver::MaterialRecord* sand = d.find("SAND");
  ASSERT_NE(sand, nullptr);
  struct Run {
    const char* name;
    double y1c, y2c, y1t, y2t;
  };
  for (const Run& r : {Run{"SAND157_RUN1", 0.0375, 0.150, 0.0375, 0.150},
                       Run{"SAND157_RUN2", 0.010, 0.040, 0.010, 0.040},
                       Run{"SAND157_RUN3", 0.0375, 0.150, 0.010, 0.040}}) {
    const ver::MaterialRecord* m = d.find(r.name);
    ASSERT_NE(m, nullptr) << r.name;
    ver::VerInput expected = sand->input;
    expected[Key::RHO] = 1.57;
    expected[Key::RHOS] = 2.2;
    expected[Key::Y1C] = r.y1c;
    expected[Key::Y2C] = r.y2c;
    expected[Key::Y1T] = r.y1t;
    expected[Key::Y2T] = r.y2t;
    for (const ver::KeyInfo& k : ver::kKeys) {
      EXPECT_EQ(m->input[k.key], expected[k.key]) << r.name << " " << k.name;
    }
  }
}

TEST(ShippedVpData, LookupIsCaseInsensitive) {
  const VpData d = ver::read_vp_data(kShipped);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.find("sand"), &d.materials[0]);
  EXPECT_EQ(d.find("Sand157_Run2"), &d.materials[2]);
  EXPECT_EQ(d.find("sand157_run3"), &d.materials[3]);
  EXPECT_EQ(d.find("SAND157"), nullptr);
  EXPECT_EQ(d.find(""), nullptr);
}

// The file's model-unit values are the report's SI values converted by the units module.
TEST(ShippedVpData, ValuesAgreeWithTheUnitsModule) {
  const VpData d = ver::read_vp_data(kShipped);
  const ver::MaterialRecord* sand = d.find("SAND");
  ASSERT_NE(sand, nullptr);
  const std::vector<std::pair<Key, double>> si = {
      {Key::RHO, 400.0},  {Key::RHOS, 2650.0}, {Key::C0G, 340.0},  {Key::C0S, 4057.0},
      {Key::B0S, 3430.0}, {Key::CVS, 750.0},   {Key::PRS0, 1.0e5}, {Key::Y1C, 200e6},
      {Key::Y2C, 400e6},  {Key::Y1T, 200e6},   {Key::Y2T, 400e6},  {Key::PCR, 1.25e9},
      {Key::PSI00, 15.0}, {Key::D0, 1.0e-4},   {Key::AKG, 0.025},  {Key::AKS, 2.0},
      {Key::GAMG, 1.4},   {Key::AHTS, 400.0},  {Key::TET00, 0.25}};
  for (const auto& [key, value] : si) {
    const double model =
        ver::units::convert(value, ver::info(key).dimension, ver::units::kSI, ver::units::kModel);
    EXPECT_NEAR(sand->input[key], model, 1e-12 * std::abs(model)) << ver::info(key).name;
  }
  // 10^LGEP1 = 1e-2 1/s = 1e-7 per 10 us
  EXPECT_NEAR(ver::units::strain_rate_from_log10_per_second(sand->input[Key::LGEP1]), 1e-7, 1e-19);
}

// ---- format features ---------------------------------------------------------------------

TEST(VpDataFormat, CommentsBlankLinesAndCrLf) {
  const std::string text =
      "\xEF\xBB\xBF* star comment\r\n"
      "# hash comment\n"
      "! bang comment\n"
      "$ dollar comment\n"
      "   * indented comment, UTF-8 is fine here: 0.1 \xC2\xB5m, 20 \xC2\xB0\x43\n"
      "\n"
      " \t \n"
      "SAND   # the name, then pairs\r\n"
      "  RHO = 0.4 ! inline bang comment\n"
      "* a comment inside a row does not end it\n"
      "\n"
      "  C0G = 0.34 # inline hash comment\n" +
      row("", without(without(sand_pairs(), "RHO"), "C0G")).substr(1);
  const VpData d = parse(text);
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  ASSERT_EQ(d.materials.size(), 1u);
  const ver::MaterialRecord& m = d.materials[0];
  EXPECT_EQ(m.name, "SAND");
  EXPECT_EQ(m.first_line, 8);
  EXPECT_EQ(m.key_line[ver::index(Key::RHO)], 9);
  EXPECT_EQ(m.key_line[ver::index(Key::C0G)], 12);
  EXPECT_EQ(m.key_line[ver::index(Key::GAMG)], 13);
  EXPECT_EQ(m.input[Key::RHO], 0.4);
  EXPECT_EQ(m.input[Key::C0G], 0.34);
}

TEST(VpDataFormat, CommasOptionalSpacesAndOneLineRows) {
  std::string line = "SAND,";
  for (const KV& p : sand_pairs()) line += p.key + "=" + p.value + " , ";
  const std::string text = line + "\nOTHER\t\tRHO =0.5,,RHOS= 2.65\n" +
                           row("", without(without(sand_pairs(), "RHO"), "RHOS")).substr(1);
  const VpData d = parse(text);
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  ASSERT_EQ(d.materials.size(), 2u);
  EXPECT_EQ(d.materials[0].input[Key::AHTS], 400.0);
  EXPECT_EQ(d.materials[0].key_line[ver::index(Key::AHTS)], 1);
  EXPECT_EQ(d.materials[1].name, "OTHER");
  EXPECT_EQ(d.materials[1].input[Key::RHO], 0.5);
  EXPECT_EQ(d.materials[1].input[Key::RHOS], 2.65);
  EXPECT_EQ(d.materials[1].first_line, 2);
  EXPECT_EQ(d.materials[1].key_line[ver::index(Key::C0G)], 3);
}

TEST(VpDataFormat, QuotedAndCaseInsensitiveNamesAndKeys) {
  std::string text = "\"Sand-1.a\"\n";
  for (const KV& p : sand_pairs()) {
    std::string key = p.key;
    std::transform(key.begin(), key.end(), key.begin(), [](char c) {
      return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    });
    text += "  " + key + " = " + p.value + "\n";
  }
  const VpData d = parse(text);
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  ASSERT_EQ(d.materials.size(), 1u);
  EXPECT_EQ(d.materials[0].name, "SAND-1.A");
  EXPECT_NE(d.find("sand-1.a"), nullptr);
  EXPECT_EQ(d.materials[0].input[Key::Y1C], 0.2);
}

TEST(VpDataFormat, FortranAndOtherNumberForms) {
  auto kv = sand_pairs();
  kv = with(kv, "RHO", "4.0d-1");
  kv = with(kv, "AHTS", "1.0D+3");
  kv = with(kv, "AN2", "1E4");
  kv = with(kv, "ANCR", "2.");
  kv = with(kv, "TET00", ".5");
  kv = with(kv, "BET", "+1");
  kv = with(kv, "GAMS", "-0.0d0");  // -0 is >= 0
  kv = with(kv, "AM2", "1d6");
  const VpData d = parse(row("SAND", kv));
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  const ver::MaterialRecord& m = d.materials.at(0);
  EXPECT_EQ(m.input[Key::RHO], 0.4);
  EXPECT_EQ(m.input[Key::AHTS], 1000.0);
  EXPECT_EQ(m.input[Key::AN2], 1e4);
  EXPECT_EQ(m.input[Key::ANCR], 2.0);
  EXPECT_EQ(m.input[Key::TET00], 0.5);
  EXPECT_EQ(m.input[Key::BET], 1.0);
  EXPECT_EQ(m.input[Key::GAMS], 0.0);
  EXPECT_EQ(m.input[Key::AM2], 1e6);
}

TEST(VpDataFormat, ReportSpellingsAreAliases) {
  auto kv = sand_pairs();
  for (KV& p : kv) {
    if (p.key == "C0G") p.key = "COG";
    if (p.key == "C0S") p.key = "cos";
    if (p.key == "B0S") p.key = "Bos";
  }
  const VpData d = parse(row("SAND", kv));
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  const ver::MaterialRecord& m = d.materials.at(0);
  EXPECT_EQ(m.input[Key::C0G], 0.34);
  EXPECT_EQ(m.input[Key::C0S], 4.057);
  EXPECT_EQ(m.input[Key::B0S], 3.43);
  EXPECT_EQ(m.key_line[ver::index(Key::B0S)], line_of(Key::B0S));
}

// The example of docs/vp_data.md (section 6) parses as documented.
TEST(VpDataFormat, DocumentedExampleParses) {
  const std::string doc = read_all(std::string(VER_SOURCE_DIR) + "/docs/vp_data.md");
  const std::size_t section = doc.find("## 6. Example");
  ASSERT_NE(section, std::string::npos);
  const std::size_t begin = doc.find("```\n", section) + 4;
  const std::size_t end = doc.find("```", begin);
  ASSERT_NE(end, std::string::npos);
  const VpData d = parse(doc.substr(begin, end - begin));
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  ASSERT_EQ(d.materials.size(), 2u);
  EXPECT_EQ(d.materials[1].name, "DENSE-SAND");
  EXPECT_EQ(d.materials[1].input[Key::Y1T], -1.0);
  EXPECT_EQ(d.materials[1].input[Key::C0S], 4.057);
}

// ---- errors ------------------------------------------------------------------------------

TEST(VpDataErrors, MissingKey) {
  expect_one_error(parse(row("SAND", without(sand_pairs(), "PSI00"))), 1, "PSI00",
                   {"SAND", "PSI00", "[0, inf) (10 us)/cm^2"});
  const VpData two = parse(sand_row("A") + row("B", without(without(sand_pairs(), "RHO"), "Y2T")));
  ASSERT_EQ(two.errors.size(), 2u) << ver::format_all(two.errors);
  EXPECT_TRUE(two.materials.empty());
  EXPECT_EQ(two.errors[0].key, "RHO");
  EXPECT_EQ(two.errors[1].key, "Y2T");
  for (const auto& e : two.errors) EXPECT_EQ(e.line, kRowLines + 1);
  EXPECT_TRUE(contains(two.errors[0].message, "(0, inf) g/cm3"));
}

TEST(VpDataErrors, UnknownKey) {
  expect_one_error(parse(sand_row() + "  RH0 = 0.4\n"), kRowLines + 1, "RH0",
                   {"unknown key RH0", "RHO, C0G", "AHTS"});
}

TEST(VpDataErrors, MisspelledKeyIsUnknownAndMissing) {
  auto kv = sand_pairs();
  kv[0].key = "RH0";
  const VpData d = parse(row("SAND", kv));
  ASSERT_EQ(d.errors.size(), 2u) << ver::format_all(d.errors);
  EXPECT_EQ(d.errors[0].key, "RH0");
  EXPECT_EQ(d.errors[0].line, 2);
  EXPECT_EQ(d.errors[1].key, "RHO");
  EXPECT_EQ(d.errors[1].line, 1);
  EXPECT_TRUE(d.materials.empty());
}

TEST(VpDataErrors, DuplicatedKey) {
  expect_one_error(parse(sand_row() + "  C0G = 0.3\n"), kRowLines + 1, "C0G",
                   {"twice", "line 3", "line 29"});
  expect_one_error(parse(sand_row() + "  cog = 0.3\n"), kRowLines + 1, "C0G",
                   {"line 3", "line 29 (as COG)"});
}

TEST(VpDataErrors, NonNumericValue) {
  for (const char* bad : {"abc", "0.4x", "1.0d", "1e", "--1", "+-1", "0x10", "1.2.3", "e3", ".",
                          "+", "-", "1.0d-3.5", "0.4=5", "1e+-3", "\xC2\xB5"}) {
    SCOPED_TRACE(bad);
    expect_one_error(parse(row("SAND", with(sand_pairs(), "RHO", bad))), line_of(Key::RHO), "RHO",
                     {quoted(bad), "not a number", "(0, inf) g/cm3"});
  }
}

TEST(VpDataErrors, NonFiniteAndOverflowingValues) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-Inf", "+INFINITY", "nan(0x1)"}) {
    SCOPED_TRACE(bad);
    expect_one_error(parse(row("SAND", with(sand_pairs(), "BET", bad))), line_of(Key::BET), "BET",
                     {quoted(bad), "not a finite number"});
  }
  for (const char* bad : {"1e999", "-1.0d400", "1e-400"}) {
    SCOPED_TRACE(bad);
    expect_one_error(parse(row("SAND", with(sand_pairs(), "BET", bad))), line_of(Key::BET), "BET",
                     {quoted(bad), "out of the range of a double"});
  }
}

TEST(VpDataErrors, DuplicatedMaterialName) {
  expect_one_error(parse(sand_row("SAND") + sand_row("sand")), kRowLines + 1, "",
                   {"SAND", "twice", "line 1", "line 29"});
}

TEST(VpDataErrors, RowWithoutPairs) {
  expect_one_error(parse("EMPTY  # nothing here\n" + sand_row()), 1, "",
                   {"EMPTY", "no KEY = value pairs", "27 keys"});
}

TEST(VpDataErrors, MalformedPairs) {
  struct Case {
    std::string line;
    std::string key;
    std::string expect;
  };
  for (const Case& c :
       {Case{"  RHO 0.4", "RHO", "expected '=' after RHO"},
        Case{"  = 3", "", "expected a key before '='"},
        Case{"  RHO =", "RHO", "missing value after 'RHO ='"},
        Case{"  RHO = , 0.4", "RHO", "missing value"},
        Case{"  cog 0.34", "C0G", "expected '=' after COG"},
        Case{"  RHO = 0.4 ; ", "", "found ';'"}, Case{"  RHO=0.4 \"x\"", "", "found '\"'"}}) {
    SCOPED_TRACE(c.line);
    auto kv = without(sand_pairs(), "RHO");
    const std::string text = "SAND\n" + c.line + "\n" + row("", kv).substr(1);
    expect_one_error(parse(text), 2, c.key, {"malformed pair", c.expect});
  }
}

TEST(VpDataErrors, MalformedMaterialName) {
  struct Case {
    std::string first;
    std::string expect;
  };
  for (const Case& c : {Case{"\"SAND", "unterminated double quote"},
                        Case{"\"\"", "a row must start with a material name"},
                        Case{"\"SA ND\"", "character ' ' in the material name"},
                        Case{"SAND;", "unexpected ';' after the material name"},
                        Case{"@SAND", "found '@'"}, Case{"RHO = 0.4", "column 1"}}) {
    SCOPED_TRACE(c.first);
    const std::string text = c.first + "\n" + row("", sand_pairs()).substr(1);
    expect_one_error(parse(text), 1, "", {c.expect});
  }
}

TEST(VpDataErrors, NonPrintableAndNonUtf8Bytes) {
  struct Case {
    std::string bytes;
    std::string expect;
  };
  for (const Case& c :
       {Case{"\x01", "0x01"}, Case{std::string(1, '\0'), "0x00"}, Case{"\x7F", "0x7F"},
        Case{"\xFF", "0xFF"}, Case{"\xC0\xAF", "0xC0"}, Case{"\xED\xA0\x80", "0xED"},
        Case{"\xE2\x82", "0xE2"}, Case{"\rx", "0x0D"}, Case{"\f", "0x0C"}}) {
    SCOPED_TRACE(c.expect);
    // in a comment line, on the name line and on a pair line
    expect_one_error(parse("* comment " + c.bytes + "\n" + sand_row()), 1, "",
                     {c.expect, "column 11", "non-printable or non-UTF-8"});
    expect_one_error(parse("SAND" + c.bytes + "\n" + row("", sand_pairs()).substr(1)), 1, "",
                     {c.expect, "column 5"});
    auto kv = with(sand_pairs(), "RHO", "0.4" + c.bytes);
    expect_one_error(parse(row("SAND", kv)), 2, "", {c.expect, "column 12"});
  }
}

TEST(VpDataErrors, LineTooLong) {
  const std::string ok_comment = "*" + std::string(4095, '-') + "\n";
  EXPECT_TRUE(parse(ok_comment + sand_row()).ok());
  const std::string long_comment = "*" + std::string(4096, '-') + "\n";
  expect_one_error(parse(long_comment + sand_row()), 1, "", {"4097", "at most 4096"});
  const std::string long_pair = "  RHO = 0.4" + std::string(4090, ' ') + "\n";
  expect_one_error(parse("SAND\n" + long_pair + row("", without(sand_pairs(), "RHO")).substr(1)), 2,
                   "", {"4101 bytes", "at most 4096"});
}

TEST(VpDataErrors, ContinuationBeforeAnyRow) {
  expect_one_error(parse("* header\n  RHO = 0.4\n  C0G = 0.34\n" + sand_row()), 2, "",
                   {"continuation line", "before any material row"});
}

TEST(VpDataErrors, NoRowAtAll) {
  expect_one_error(parse(""), 0, "", {"no material row"});
  expect_one_error(parse("* only a comment\n\n"), 0, "", {"no material row"});
}

TEST(VpDataErrors, ErrorsAnywhereDiscardAllMaterials) {
  const VpData d = parse(sand_row("A") + sand_row("B") + "  XX = 1\n" + sand_row("C"));
  EXPECT_EQ(d.errors.size(), 1u) << ver::format_all(d.errors);
  EXPECT_TRUE(d.materials.empty());
  EXPECT_EQ(d.find("A"), nullptr);
}

TEST(VpDataErrors, ErrorCountIsCapped) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "\x01\n";
  const VpData d = parse(text);
  ASSERT_EQ(d.errors.size(), 1001u);
  EXPECT_TRUE(contains(d.errors.back().message, "too many errors"));
  EXPECT_TRUE(d.materials.empty());
}

TEST(VpDataErrors, OversizedText) {
  const std::string big(16u * 1024u * 1024u + 1u, ' ');
  expect_one_error(parse(big), 0, "", {"16 MiB"});
}

// ---- files -------------------------------------------------------------------------------

TEST(VpDataFile, MissingFileNamesThePath) {
  const std::string path = "/nonexistent-vp-dir/VP_data_missing";
  const VpData d = ver::read_vp_data(path);
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_TRUE(d.materials.empty());
  EXPECT_EQ(d.errors[0].file, path);
  EXPECT_TRUE(contains(d.errors[0].message, path)) << d.errors[0].message;
}

TEST(VpDataFile, DirectoryIsAnError) {
  const VpData d = ver::read_vp_data(VER_DATA_DIR);
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_TRUE(contains(d.errors[0].message, "directory"));
}

TEST(VpDataFile, FileOver16MiBIsAnError) {
  const std::filesystem::path path =
      std::filesystem::path(testing::TempDir()) / "test_vp_data_oversized.tmp";
  {
    std::ofstream out(path, std::ios::binary);
    const std::string comment = "*" + std::string(1023, '-') + "\n";  // 1 KiB
    for (int i = 0; i < 16 * 1024; ++i) out << comment;
    out << sand_row();
  }
  const VpData d = ver::read_vp_data(path);
  std::filesystem::remove(path);
  ASSERT_EQ(d.errors.size(), 1u) << ver::format_all(d.errors);
  EXPECT_EQ(d.errors[0].file, path.string());
  EXPECT_TRUE(contains(d.errors[0].message, "16 MiB"));
  EXPECT_TRUE(d.materials.empty());
}

TEST(VpDataFile, ReadsCrLfFileInBinary) {
  const std::filesystem::path path =
      std::filesystem::path(testing::TempDir()) / "test_vp_data_crlf.tmp";
  std::string text = sand_row();
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  {
    std::ofstream out(path, std::ios::binary);
    out << crlf;
  }
  const VpData d = ver::read_vp_data(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  EXPECT_EQ(d.materials.at(0).input[Key::AHTS], 400.0);
}

}  // namespace

// ---- optional keys: model levels and solver controls ------------------------------------

TEST(VpDataOptions, DefaultsAreTheFullModel) {
  const VpData d = parse(sand_row());
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  const ver::MaterialOptions& o = d.materials[0].options;
  EXPECT_TRUE(o.levels.strength);
  EXPECT_EQ(o.levels.heat, ver::HeatExchange::kKinetic);
  EXPECT_EQ(o.levels.compaction, ver::Compaction::kKinetic);
  EXPECT_EQ(o.fit, ver::YieldFitForm::kAsPrinted);
  EXPECT_EQ(o.levels.solver.tolerance, 1e-13);
  EXPECT_EQ(o.levels.solver.max_iterations, 60);
  EXPECT_FALSE(o.levels.frame_entropy);  // FRAME = 0: the kinetics at S_n
}

TEST(VpDataOptions, AreReadWithTheirLines) {
  const VpData d = parse(sand_row() +
                         "  STRENGTH = 0  HEATX = 2\n  compact = 1, YFIT = 1 NTOL = 1d-10\n"
                         "  NMAXIT = 25\n  FRAME = 1\n");
  ASSERT_TRUE(d.ok()) << ver::format_all(d.errors);
  const ver::MaterialRecord& r = d.materials[0];
  EXPECT_FALSE(r.options.levels.strength);
  EXPECT_EQ(r.options.levels.heat, ver::HeatExchange::kEquilibrium);
  EXPECT_EQ(r.options.levels.compaction, ver::Compaction::kEquilibrium);
  EXPECT_EQ(r.options.fit, ver::YieldFitForm::kSelfConsistent);
  EXPECT_EQ(r.options.levels.solver.tolerance, 1e-10);
  EXPECT_EQ(r.options.levels.solver.max_iterations, 25);
  EXPECT_EQ(r.option_line[static_cast<std::size_t>(ver::OptionKey::HEATX)], kRowLines + 1);
  EXPECT_EQ(r.option_line[static_cast<std::size_t>(ver::OptionKey::NMAXIT)], kRowLines + 3);
  EXPECT_TRUE(r.options.levels.frame_entropy);
  EXPECT_EQ(r.option_line[static_cast<std::size_t>(ver::OptionKey::FRAME)], kRowLines + 4);
  EXPECT_EQ(r.option_line[static_cast<std::size_t>(ver::OptionKey::STRENGTH)], kRowLines + 1);
}

TEST(VpDataOptions, BadValuesNameTheKeyAndTheAllowedValues) {
  expect_one_error(parse(sand_row() + "  HEATX = 3\n"), kRowLines + 1, "HEATX",
                   {"HEATX = 3", "0 kinetic", "2 instantaneous"});
  expect_one_error(parse(sand_row() + "  STRENGTH = 0.5\n"), kRowLines + 1, "STRENGTH",
                   {"1 on", "0 off"});
  expect_one_error(parse(sand_row() + "  NTOL = 0\n"), kRowLines + 1, "NTOL", {"(0, 1e-3]"});
  expect_one_error(parse(sand_row() + "  NMAXIT = 2.5\n"), kRowLines + 1, "NMAXIT", {"[1, 1000]"});
  expect_one_error(parse(sand_row() + "  FRAME = 2\n"), kRowLines + 1, "FRAME",
                   {"FRAME = 2", "0 at S_n", "1 at the step's end state"});
  expect_one_error(parse(sand_row() + "  NTOL = 1d-12\n  FRAME = 0.5\n"), kRowLines + 2, "FRAME",
                   {"FRAME = 0.5"});
  expect_one_error(parse(sand_row() + "  COMPACT = x\n"), kRowLines + 1, "COMPACT",
                   {"not a number"});
  expect_one_error(parse(sand_row() + "  YFIT = 1\n  YFIT = 0\n"), kRowLines + 2, "YFIT",
                   {"twice", "line 29", "line 30"});
}
