// The JSON summary of a run: deck, mode, mesh, cycles, wall time, step range, mass and energy
// balance, hook calls and iterations, the theta range, the profiles written and the status.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro/output/provenance.hpp"
#include "driver_stub/hydro/output/restart.hpp"

namespace ver::hydro {

/// How the run ended and where it came from (the summary's status, resume_dump, run_id,
/// provenance and deck_resolved entries).
struct SummaryRun {
  std::string status;       // "completed", "interrupted", "stopped at ...", "failed: ..."
  std::string resume_dump;  // the dump to resume from (empty: none)
  Provenance provenance;
  std::string resolved_deck;                // the text of deck_resolved.in
  std::vector<std::string> range_warnings;  // states outside the model's fitted range
};

std::string summary_json(const Hydro& h, const RunBook& book, double wall_seconds,
                         const SummaryRun& run);

/// timing.json: the threads, the wall time, cell updates (cells x cycles) per second, and per
/// VER hook and per host material the calls, cells, wall time and ns per cell; the whole VER
/// cost per cell and cycle (all hooks / VERDRV cells) and a host material's (EOS + strength /
/// strength-update or EOS cells, per cycle). Kept apart from summary.json, which does not
/// depend on the clock or the thread count (but its wall_time_s and cycles_per_second lines).
std::string timing_json(const Hydro& h, double wall_seconds);

}  // namespace ver::hydro
