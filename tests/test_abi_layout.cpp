// The generator of the ABI files (abi/gen/ver_abi_gen.cpp): it rewrites byte for byte the C
// header, the Fortran module and the C++ views the library was compiled with; the header and
// the module describe the same ABI (every named constant of one appears in the other with the
// same value); and the constants are those of the tables (isv/table.hpp, abi/dc_table.hpp,
// ep_module/vp_keys.hpp, vp_options.hpp).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "abi/dc_table.hpp"
#include "ep_module/vp_keys.hpp"
#include "ep_module/vp_options.hpp"
#include "isv/layout.hpp"
#include "isv/table.hpp"

namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Text without /* ... */ comments.
std::string without_block_comments(std::string text) {
  for (std::size_t open = text.find("/*"); open != std::string::npos; open = text.find("/*")) {
    const std::size_t close = text.find("*/", open + 2);
    text.erase(open, close == std::string::npos ? std::string::npos : close + 2 - open);
  }
  return text;
}

bool ident(char c) {
  return std::isupper(static_cast<unsigned char>(c)) ||
         std::isdigit(static_cast<unsigned char>(c)) || c == '_';
}

/// Every "VER_NAME = integer" followed by ',', '}' or a line end (C enumerators and Fortran
/// integer parameters; a real such as 100001.0_c_double does not match).
std::map<std::string, long> constants(const std::string& text) {
  std::map<std::string, long> out;
  for (std::size_t at = text.find("VER_"); at != std::string::npos;
       at = text.find("VER_", at + 1)) {
    if (at > 0 && ident(text[at - 1])) continue;
    std::size_t i = at;
    while (i < text.size() && ident(text[i])) ++i;
    const std::string name = text.substr(at, i - at);
    while (i < text.size() && text[i] == ' ') ++i;
    if (i >= text.size() || text[i] != '=' || (i + 1 < text.size() && text[i + 1] == '=')) continue;
    ++i;
    while (i < text.size() && text[i] == ' ') ++i;
    const std::size_t start = i;
    if (i < text.size() && text[i] == '-') ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    std::size_t end = i;
    while (end < text.size() && text[end] == ' ') ++end;
    if (i == start || end >= text.size() ||
        !(text[end] == ',' || text[end] == '}' || text[end] == '\n'))
      continue;
    out.emplace(name, std::stol(text.substr(start, i - start)));
  }
  return out;
}

const std::filesystem::path kGenerated = VER_GENERATED_DIR;

std::map<std::string, long> header_constants() {
  return constants(without_block_comments(read(kGenerated / "abi/ver_abi.h")));
}

std::map<std::string, long> module_constants() {
  return constants(read(kGenerated / "abi/ver_abi.f90"));
}

TEST(AbiGenerator, RewritesTheFilesTheLibraryWasBuiltWith) {
  const std::filesystem::path out =
      std::filesystem::path(::testing::TempDir()) / "ver_abi_gen_output";
  std::filesystem::remove_all(out);
  const std::string command =
      std::string("\"") + VER_ABI_GEN + "\" \"" + VER_SOURCE_DIR + "\" \"" + out.string() + "\"";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* file : {"abi/ver_abi.h", "abi/ver_abi.f90", "isv/state.hpp", "isv/views.hpp"}) {
    const std::string built = read(kGenerated / file);
    EXPECT_GT(built.size(), 1000u) << file;
    EXPECT_EQ(read(out / file), built) << file;
  }
  std::filesystem::remove_all(out);
}

TEST(AbiGenerator, ConstantsFollowTheTables) {
  const auto h = header_constants();
  for (std::size_t j = 0; j < ver::kKeys.size(); ++j)
    EXPECT_EQ(h.at("VER_UI_" + std::string(ver::kKeys[j].name)), static_cast<long>(j + 1));
  for (std::size_t j = 0; j < ver::kOptions.size(); ++j)
    EXPECT_EQ(h.at("VER_UI_" + std::string(ver::kOptions[j].name)),
              static_cast<long>(ver::kKeyCount + j + 1));
  EXPECT_EQ(h.at("VER_NUI"), static_cast<long>(ver::kKeyCount + ver::kOptionCount));
  const auto& dc = ver::abi::dc_table::kRows;
  for (std::size_t j = 0; j < dc.size(); ++j)
    EXPECT_EQ(h.at("VER_DC_" + std::string(dc[j].name)),
              static_cast<long>(ver::abi::dc_table::kFirstRow) + static_cast<long>(j));
  EXPECT_EQ(h.at("VER_NDC"), ver::abi::kDcCount);
  for (const ver::abi::DcRow& r : dc) EXPECT_EQ(r.in_private, r.restore != nullptr) << r.name;
  const auto& ce = ver::isv::ce_variables();
  for (std::size_t j = 0; j < ce.size(); ++j)
    EXPECT_EQ(h.at("VER_CE_" + std::string(ce[j].key)), static_cast<long>(j + 1));
  const auto& eos = ver::isv::eos_variables();
  for (std::size_t j = 0; j < eos.size(); ++j)
    EXPECT_EQ(h.at("VER_EOS_" + std::string(eos[j].key)), static_cast<long>(j + 1));
  EXPECT_EQ(h.at("VER_NX_CE"), static_cast<long>(ce.size()));
  EXPECT_EQ(h.at("VER_NX_EOS"), static_cast<long>(eos.size()));
  // The table's rows, one by one, as the header names them.
  for (const ver::isv::Row& r : ver::isv::table::kRows) {
    for (std::size_t j = 0; j < r.width; ++j) {
      const std::string suffix =
          r.width == 1 ? std::string() : std::string(ver::isv::kDeviatorSuffix[j]);
      EXPECT_EQ(h.at("VER_CE_" + std::string(r.ce_key) + suffix), static_cast<long>(r.offset + j));
      if (r.group == ver::isv::Group::kEos) {
        EXPECT_EQ(h.at("VER_EOS_" + std::string(r.eos_key) + suffix),
                  static_cast<long>(r.offset + j));
      }
    }
  }
}

TEST(AbiLayout, HeaderAndFortranModuleAgree) {
  const auto h = header_constants();
  const auto f = module_constants();
  EXPECT_GT(h.size(), 140u);
  EXPECT_EQ(h, f);
  const std::string module = read(kGenerated / "abi/ver_abi.f90");
  EXPECT_NE(module.find("VER_LAYOUT_TAG = 100001.0_c_double"), std::string::npos);
  EXPECT_NE(read(kGenerated / "abi/ver_abi.h").find("#define VER_LAYOUT_TAG 100001.0"),
            std::string::npos);
}

TEST(AbiLayout, EveryEntryPointHasAFortranInterface) {
  const std::string module = read(kGenerated / "abi/ver_abi.f90");
  for (const char* name :
       {"verabi_", "verreg_", "verdes_", "eosvei_", "eosvek_", "uinep_", "uinchk_", "uinisv_",
        "verdrv_", "verswp_", "versto_", "eosvev_", "eosves_"})
    EXPECT_NE(module.find(std::string("name=\"") + name + "\""), std::string::npos) << name;
}

}  // namespace
