// `ver run DECK`: a whole run with its outputs (docs/host.md, "Output"): profiles CSV at the
// edit times (and t = 0, tstop), tracer histories, restart dumps, a JSON summary, progress.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "driver_stub/hydro/hydro.hpp"

namespace ver::hydro {

struct RunOptions {
  std::filesystem::path out_dir;  // created if missing
  std::filesystem::path resume;   // a restart dump to continue from (empty: start at t = 0)
  long stop_cycle = 0;            // stop after this cycle with a dump (0: run to tstop)
  std::FILE* log = stdout;        // progress and edit lines (nullptr: quiet)
  bool progress_bar = false;      // a bar on stdout
};

struct RunOutcome {
  bool completed = false;  // reached tstop
  bool failed = false;     // a cycle failed (message in `message`)
  std::string message;
  double wall_seconds = 0.0;
  std::filesystem::path summary;  // the summary file
};

/// Runs h (made from its deck) with outputs into options.out_dir. Throws DumpError for a bad
/// resume dump and std::runtime_error for I/O failures; a failing cycle ends the run with
/// outcome.failed and a summary saying so.
RunOutcome run_deck(Hydro& h, const RunOptions& options);

}  // namespace ver::hydro
