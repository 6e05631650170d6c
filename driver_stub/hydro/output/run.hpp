// `ver run DECK`: a whole run with its outputs (docs/host.md, "Output"): profiles CSV at the
// edit times (and t = 0, tstop), tracer histories, restart dumps, a JSON summary, progress.
#pragma once

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro/output/provenance.hpp"

namespace ver::hydro {

struct RunOptions {
  std::filesystem::path out_dir;  // created if missing
  std::filesystem::path resume;   // a restart dump to continue from (empty: start at t = 0)
  long stop_cycle = 0;            // stop after this cycle with a dump (0: run to tstop)
  std::FILE* log = stdout;        // progress and edit lines (nullptr: quiet)
  bool progress_bar = false;      // a bar on stdout
  bool force = false;     // delete another run's files in out_dir first (else the run refuses)
  Provenance provenance;  // version, command line, VP_data file (run id and rows: run_deck's)
  /// Set non-zero by a signal handler (the caller's): the run finishes the cycle, writes the
  /// profile due, a dump, the tracers and a summary with status "interrupted", and returns.
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

struct RunOutcome {
  bool completed = false;      // reached tstop
  bool failed = false;         // a cycle failed (message in `message`)
  bool interrupted = false;    // stopped by options.interrupt (dump in `dump`)
  std::filesystem::path dump;  // the dump written at a stop or an interrupt
  std::string message;
  double wall_seconds = 0.0;
  std::filesystem::path summary;  // the summary file
};

/// Runs h (made from its deck) with outputs into options.out_dir (prepared by
/// prepare_run_folder: another run's files refused unless options.force). Throws DumpError
/// for a bad resume dump, RunFolderError for a refused folder and std::runtime_error for I/O
/// failures; a failing cycle ends the run with outcome.failed and a summary saying so.
RunOutcome run_deck(Hydro& h, const RunOptions& options);

}  // namespace ver::hydro
