// The mock host reaches the VER model only through the extern "C" hooks (docs/model.md section 1,
// the host contract): no file of driver_stub/hydro (nor of the 2D host, driver_stub/hydro2d)
// includes a library header other than abi/ver_abi.h. One exception: the P-alpha comparator
// (docs/palpha.md) is a host material layered over the VER model's solid EOS (report eq. 11) so
// that the two models differ only in their treatment of porosity; its solid, p_alpha_solid.cpp
// alone, may include the eos_module headers of that solid phase, and nothing else of the library.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

/// Every header a file of `dir` includes from the project: the host's own folders, the ABI, and
/// the P-alpha solid's exception. Returns the number of files read.
int check_includes(const std::filesystem::path& dir) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext != ".cpp" && ext != ".hpp") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.rfind("#include \"", 0) != 0) continue;
      const std::string header = line.substr(10, line.find('"', 10) - 10);
      const bool own = header.rfind("driver_stub/hydro/", 0) == 0 ||
                       header.rfind("driver_stub/hydro2d/", 0) == 0;
      const std::string file = entry.path().filename().string();
      const bool solid_file = file == "p_alpha_solid.cpp";
      const bool solid_header = header == "eos_module/constants.hpp" ||
                                header == "eos_module/phases.hpp" ||
                                header == "eos_module/potential.hpp";
      EXPECT_TRUE(own || header == "abi/ver_abi.h" || (solid_file && solid_header))
          << entry.path().filename().string() << ":" << number << " includes " << header;
    }
  }
  return files;
}

TEST(HydroIsolation, OnlyTheAbiHeaderFromTheLibrary) {
  const std::filesystem::path stub = std::filesystem::path(VER_SOURCE_DIR) / "driver_stub";
  // the role folders (input, materials, cycle, remap, output) are read too
  EXPECT_GT(check_includes(stub / "hydro"), 100);
  EXPECT_GT(check_includes(stub / "hydro2d"), 0);  // the 2D host, which reuses the 1D host's
}

/// docs/host.md section 0 lists the host's folders and their files: the list is the tree.
TEST(HydroIsolation, TheFolderTreeOfHostMdIsTheCode) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(VER_SOURCE_DIR) / "driver_stub" / "hydro";
  std::set<std::string> documented, actual;
  std::ifstream doc(fs::path(VER_SOURCE_DIR) / "docs" / "host.md");
  std::string line, folder;
  bool in_tree = false, in_block = false;
  while (std::getline(doc, line)) {
    if (line.rfind("## 0.", 0) == 0) in_tree = true;
    if (!in_tree) continue;
    if (line.rfind("```", 0) == 0) {
      if (in_block) break;
      in_block = true;
      continue;
    }
    if (!in_block || line.empty()) continue;
    std::istringstream words(line);
    std::string word;
    if (line[0] != ' ') {
      words >> folder;  // "input/  what it holds"
      continue;
    }
    while (words >> word) documented.insert(folder + word);
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext == ".cpp" || ext == ".hpp") actual.insert(fs::relative(entry.path(), dir).string());
  }
  EXPECT_EQ(documented, actual);
  EXPECT_GT(actual.size(), 100u);
}

}  // namespace
