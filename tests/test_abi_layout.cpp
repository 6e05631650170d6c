// The C header and the Fortran module describe the same ABI: every named constant of
// abi/ver_abi.h appears in abi/ver_abi.f90 with the same value, and vice versa.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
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

std::map<std::string, long> header_constants() {
  return constants(without_block_comments(read(VER_SOURCE_DIR "/abi/ver_abi.h")));
}

std::map<std::string, long> module_constants() {
  return constants(read(VER_SOURCE_DIR "/abi/ver_abi.f90"));
}

TEST(AbiLayout, HeaderAndFortranModuleAgree) {
  const auto h = header_constants();
  const auto f = module_constants();
  EXPECT_GT(h.size(), 140u);
  EXPECT_EQ(h, f);
  const std::string module = read(VER_SOURCE_DIR "/abi/ver_abi.f90");
  EXPECT_NE(module.find("VER_LAYOUT_TAG = 100001.0_c_double"), std::string::npos);
  EXPECT_NE(read(VER_SOURCE_DIR "/abi/ver_abi.h").find("#define VER_LAYOUT_TAG 100001.0"),
            std::string::npos);
}

TEST(AbiLayout, EveryEntryPointHasAFortranInterface) {
  const std::string module = read(VER_SOURCE_DIR "/abi/ver_abi.f90");
  for (const char* name :
       {"verabi_", "verreg_", "verdes_", "eosvei_", "eosvek_", "uinep_", "uinchk_", "uinisv_",
        "verdrv_", "verswp_", "versto_", "eosvev_", "eosves_"})
    EXPECT_NE(module.find(std::string("name=\"") + name + "\""), std::string::npos) << name;
}

}  // namespace
