// Shared pieces of the ver command-line tool: exit codes, error kinds, the global options and
// loading a material from VP_data.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "eos_module/status.hpp"
#include "ep_module/derived.hpp"
#include "ep_module/material.hpp"

namespace CLI {
class App;
}

namespace ver::cli {

// One exit code per failure class, the same in every subcommand (listed by `ver --help`).
inline constexpr int kExitOk = 0;
inline constexpr int kExitInput = 1;        // input files: deck, VP_data, path file, dump
inline constexpr int kExitUsage = 2;        // bad command-line options
inline constexpr int kExitFailed = 3;       // a computation did not succeed (EOS, cycle, ...)
inline constexpr int kExitOutput = 4;       // an output cannot be written, or a refused --out
inline constexpr int kExitInterrupted = 5;  // SIGINT / SIGTERM: stopped with a restart dump
inline constexpr int kExitInternal = 70;    // an unexpected exception (a bug: please report)

/// The exit codes as the --help footer lists them.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 input file error (deck, VP_data, path file, restart dump); "
    "2 bad command line; 3 a computation failed (EOS state, Hugoniot point, material point, "
    "hydro cycle, no shock state); 4 output error (cannot write, or --out holds another run); "
    "5 interrupted by SIGINT/SIGTERM (restart dump written); 70 internal error.";

/// A bad command-line value; the message names the option and the allowed range.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An input-file error; the message holds every diagnostic, one per line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output that cannot be written (or an output folder refused); exit code kExitOutput.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GlobalOptions {
  std::string vp_data;       // --vp-data; empty: use the default search
  std::string command_line;  // the tool's arguments as called (provenance of outputs)
};

/// argv joined by blanks, words with blanks or quotes single-quoted (a shell reads it back).
std::string joined_command_line(int argc, char** argv);

/// A registered subcommand and the action to run when it was selected.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// --vp-data, else $VER_VP_DATA, else ./data/VP_data, else <prefix>/share/ver/VP_data.
std::filesystem::path resolve_vp_data(const GlobalOptions& global);

/// The material `name` (case-insensitive) from the resolved VP_data file; throws InputError.
struct LoadedMaterial {
  std::filesystem::path file;
  Material material;
};
LoadedMaterial load(const GlobalOptions& global, std::string_view name,
                    std::optional<YieldFitForm> form = std::nullopt);

/// Short machine-readable name of a status ("ok", "no_convergence", ...).
std::string_view status_name(eos::EosStatus status);

/// A number with 17 significant digits (round-trips a double).
std::string number(double value);

/// A value the user gave, echoed in its shortest round-trip form (0.4, not 0.40000000000000002).
std::string echo(double value);

}  // namespace ver::cli
