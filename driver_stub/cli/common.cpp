#include "driver_stub/cli/common.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>
#include <vector>

#include "ep_module/diagnostic.hpp"

namespace ver::cli {

namespace fs = std::filesystem;

namespace {

/// <prefix>/share/ver/VP_data with <prefix> the parent of the executable's directory.
fs::path installed_vp_data() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path().parent_path() / "share" / "ver" / "VP_data";
}

}  // namespace

fs::path resolve_vp_data(const GlobalOptions& global) {
  if (!global.vp_data.empty()) return global.vp_data;
  if (const char* env = std::getenv("VER_VP_DATA"); env != nullptr && *env != '\0') return env;
  std::vector<fs::path> tried{fs::path("data") / "VP_data"};
  if (fs::path installed = installed_vp_data(); !installed.empty()) tried.push_back(installed);
  std::string list;
  for (const fs::path& candidate : tried) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
    list += (list.empty() ? "" : ", ") + candidate.string();
  }
  throw InputError(fmt::format(
      "no VP_data file found (tried {}); give one with --vp-data PATH or VER_VP_DATA", list));
}

LoadedMaterial load(const GlobalOptions& global, std::string_view name,
                    std::optional<YieldFitForm> form) {
  const fs::path file = resolve_vp_data(global);
  MaterialResult result = load_material(file, name, form);
  if (!result.material) {
    if (result.errors.empty())
      throw InputError(fmt::format("{}: cannot build material '{}'", file.string(), name));
    throw InputError(format_all(result.errors));
  }
  return {file, std::move(*result.material)};
}

std::string joined_command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    std::string word(argv[i]);
    if (word.empty() || word.find_first_of(" \t'\"\\$`*?;&|<>()") != std::string::npos) {
      std::string quoted = "'";
      for (const char ch : word) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      word = quoted + "'";
    }
    out += (i > 0 ? " " : "") + word;
  }
  return out;
}

std::string_view status_name(eos::EosStatus status) {
  return eos::name(status);
}

std::string number(double value) {
  return fmt::format("{:.17g}", value);
}

std::string echo(double value) {
  return fmt::format("{}", value);
}

}  // namespace ver::cli
