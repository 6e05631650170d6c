// Shared helpers of the VP_data reader tests (test_vp_data, test_vp_data_validation): parsing
// text under a fixed file name, a valid SAND row written one key per line (so that every key has
// a known line), and the check of exactly one diagnostic on a key and a line.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "ep_module/vp_data.hpp"

namespace vp_test {

using ver::Key;
using ver::VpData;

inline const std::string kShipped = std::string(VER_DATA_DIR) + "/VP_data";
inline constexpr const char* kFile = "test.vp";

inline VpData parse(std::string_view text) {
  return ver::parse_vp_data(text, kFile);
}

/// "text" in double quotes, as the messages quote values. (Built with fmt: GCC 12 at -O3 gives a
/// false -Wrestrict for a literal + std::string + literal chain here.)
inline std::string quoted(std::string_view text) {
  return fmt::format("\"{}\"", text);
}

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

// ---- a valid row written one key per line: the name on line `first`, key i on first + 1 + i

struct KV {
  std::string key;
  std::string value;
};

inline std::vector<KV> sand_pairs() {
  return {{"RHO", "0.4"},   {"C0G", "0.34"}, {"GAMG", "1.4"},  {"RHOS", "2.65"}, {"C0S", "4.057"},
          {"B0S", "3.43"},  {"ALF", "0.1"},  {"BET", "1"},     {"GAMS", "0.55"}, {"CVS", "7.5e-4"},
          {"PRS0", "1e-4"}, {"LGEP1", "-2"}, {"LGEP2", "3"},   {"Y1C", "0.2"},   {"Y2C", "0.4"},
          {"Y1T", "0.2"},   {"Y2T", "0.4"},  {"AN2", "1e4"},   {"AM2", "1e6"},   {"TET00", "0.25"},
          {"PCR", "1.25"},  {"ANCR", "4"},   {"PSI00", "150"}, {"D0", "0.01"},   {"AKG", "2.5e-12"},
          {"AKS", "2e-10"}, {"AHTS", "400"}};
}

inline std::vector<KV> with(std::vector<KV> kv, const std::string& key, const std::string& value) {
  for (KV& p : kv) {
    if (p.key == key) p.value = value;
  }
  return kv;
}

inline std::vector<KV> without(std::vector<KV> kv, const std::string& key) {
  std::erase_if(kv, [&](const KV& p) { return p.key == key; });
  return kv;
}

inline std::string row(const std::string& name, const std::vector<KV>& kv) {
  std::string out = name + "\n";
  for (const KV& p : kv) out += "  " + p.key + " = " + p.value + "\n";
  return out;
}

inline std::string sand_row(const std::string& name = "SAND") {
  return row(name, sand_pairs());
}

inline int line_of(Key k, int first = 1) {
  return first + 1 + static_cast<int>(ver::index(k));
}
inline constexpr int kRowLines = 28;  // name + 27 keys

inline void expect_one_error(const VpData& d, int line, const std::string& key,
                             const std::vector<std::string>& parts) {
  ASSERT_EQ(d.errors.size(), 1u) << ver::format_all(d.errors);
  EXPECT_TRUE(d.materials.empty());
  const ver::Diagnostic& e = d.errors.front();
  EXPECT_EQ(e.file, kFile);
  EXPECT_EQ(e.line, line) << e.format();
  EXPECT_EQ(e.key, key) << e.format();
  for (const std::string& part : parts) EXPECT_TRUE(contains(e.message, part)) << e.format();
}

}  // namespace vp_test
