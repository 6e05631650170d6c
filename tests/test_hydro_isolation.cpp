// The mock host reaches the VER model only through the extern "C" hooks (SPEC section 1, the
// host contract): no file of driver_stub/hydro includes a library header other than
// abi/ver_abi.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

TEST(HydroIsolation, OnlyTheAbiHeaderFromTheLibrary) {
  const std::filesystem::path dir = std::filesystem::path(VER_SOURCE_DIR) / "driver_stub" / "hydro";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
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
      const bool own = header.rfind("driver_stub/hydro/", 0) == 0;
      EXPECT_TRUE(own || header == "abi/ver_abi.h")
          << entry.path().filename().string() << ":" << number << " includes " << header;
    }
  }
  EXPECT_GT(files, 30);
}

}  // namespace
