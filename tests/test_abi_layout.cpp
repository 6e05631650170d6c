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
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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
  EXPECT_NE(module.find("VER_LAYOUT_TAG = 100002.0_c_double"), std::string::npos);
  EXPECT_NE(read(kGenerated / "abi/ver_abi.h").find("#define VER_LAYOUT_TAG 100002.0"),
            std::string::npos);
}

TEST(AbiLayout, EveryEntryPointHasAFortranInterface) {
  const std::string module = read(kGenerated / "abi/ver_abi.f90");
  for (const char* name :
       {"verabi_", "verreg_", "verdes_", "eosvei_", "eosvek_", "uinep_", "uinchk_", "uinisv_",
        "verdrv_", "verswp_", "versto_", "eosvev_", "eosvew_", "eosves_", "eosvet_"})
    EXPECT_NE(module.find(std::string("name=\"") + name + "\""), std::string::npos) << name;
}

}  // namespace

namespace {

/// The (index, name) pairs of the tables of docs/abi.md section 3: a cell "N", "N, M" or "N..M"
/// followed by a cell whose first backticked words are the names ("`VER_DC_EDOT1`,
/// `VER_DC_EDOT2`"; "`VER_GC_UNIT_LENGTH/MASS`" stands for VER_GC_UNIT_LENGTH, VER_GC_UNIT_MASS;
/// one name over a range "21..34" is the range's first index).
std::vector<std::pair<long, std::string>> documented_indices(const std::string& doc) {
  std::vector<std::pair<long, std::string>> out;
  const std::size_t from = doc.find("## 3. The arrays"), to = doc.find("## 4. ");
  std::istringstream lines(doc.substr(from, to - from));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("|", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    for (std::size_t c = 0; c + 1 < cells.size(); ++c) {
      std::vector<long> idx;
      std::string text = cells[c];
      bool range = text.find("..") != std::string::npos;
      for (char& ch : text)
        if (ch == ',' || ch == '.') ch = ' ';
      std::istringstream words(text);
      std::string w;
      bool numeric = true;
      while (words >> w) {
        if (w.find_first_not_of("0123456789") != std::string::npos) numeric = false;
        if (numeric) idx.push_back(std::stol(w));
      }
      if (!numeric || idx.empty()) continue;
      std::vector<std::string> names;
      const std::string& cell = cells[c + 1];
      for (std::size_t at = cell.find("`VER_"); at != std::string::npos;
           at = cell.find("`VER_", at + 1)) {
        const std::size_t end = cell.find('`', at + 1);
        std::string name = cell.substr(at + 1, end - at - 1);
        const std::size_t slash = name.find('/');
        if (slash == std::string::npos) {
          names.push_back(name);
        } else {  // PREFIX_A/B/C
          const std::size_t stem = name.rfind('_', slash) + 1;
          std::istringstream parts(name.substr(stem));
          for (std::string p; std::getline(parts, p, '/');)
            names.push_back(name.substr(0, stem) + p);
        }
        if (cell.compare(end + 1, 2, ", ") != 0) break;  // a list goes on after ", "
      }
      if (names.empty()) continue;
      if (range && names.size() > 1) {  // N..M over M - N + 1 names
        const long first = idx.front();
        idx.clear();
        for (std::size_t i = 0; i < names.size(); ++i) idx.push_back(first + static_cast<long>(i));
      }
      for (std::size_t i = 0; i < names.size() && i < idx.size(); ++i)
        out.emplace_back(idx[i], names[i]);
      ++c;
    }
  }
  return out;
}

}  // namespace

TEST(AbiDocs, TheArrayTablesOfAbiMdAreTheGeneratedHeaders) {
  const std::map<std::string, long> header = header_constants();
  const auto doc = documented_indices(read(std::filesystem::path(VER_SOURCE_DIR) / "docs/abi.md"));
  std::set<std::string> seen;
  for (const auto& [index, name] : doc) {
    SCOPED_TRACE(name);
    const auto it = header.find(name);
    ASSERT_NE(it, header.end()) << "docs/abi.md names a constant the header does not define";
    EXPECT_EQ(index, it->second) << "docs/abi.md gives another index than the header";
    EXPECT_TRUE(seen.insert(name).second) << "documented twice";
  }
  // and every index of UI, GC, DC, EC the header defines is in the tables
  for (const auto& [name, value] : header)
    for (const char* prefix : {"VER_UI_", "VER_GC_", "VER_DC_", "VER_EC_"})
      if (name.rfind(prefix, 0) == 0) {
        EXPECT_EQ(seen.count(name), 1u) << name << " undocumented";
      }
  EXPECT_EQ(seen.size(), 34u + 7u + 21u + 6u);
}

TEST(AbiDocs, TheCeTableOfAbiMdIsTheVariableTable) {
  const std::string doc = read(std::filesystem::path(VER_SOURCE_DIR) / "docs/abi.md");
  const std::size_t from = doc.find("## 4. The extra variables"), to = doc.find("EOS group");
  std::istringstream lines(doc.substr(from, to - from));
  const auto& ce = ver::isv::ce_variables();
  std::size_t rows = 0;
  std::string line;
  while (std::getline(lines, line)) {
    // | rows | keys | meaning | unit | IADVCT | ITYPE | initial |
    if (line.rfind("| ", 0) != 0 || line.rfind("| rows", 0) == 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 6u) << line;
    std::istringstream keys(cells[1]), iadvct(cells[4]);
    std::string types = cells[5];
    for (char& ch : types)
      if (ch == ',') ch = ' ';
    std::istringstream itype(types);
    int advect = -1, type = 0;
    iadvct >> advect;
    std::size_t first = 0, last = 0;
    char dash = 0;
    std::istringstream(cells[0]) >> first >> dash >> last;
    if (dash != '-') last = first;
    for (std::size_t r = first; r <= last; ++r, ++rows) {
      SCOPED_TRACE(line);
      ASSERT_LE(r, ce.size());
      ASSERT_EQ(r, rows + 1) << "the rows follow each other";
      std::string key;
      keys >> key;
      if (!(itype >> type)) type = 0;
      const ver::isv::Variable& v = ce[r - 1];
      EXPECT_EQ(key, v.key);
      EXPECT_EQ(advect, static_cast<int>(v.advection));
      EXPECT_EQ(type, v.type);
    }
  }
  EXPECT_EQ(rows, ce.size());
}
