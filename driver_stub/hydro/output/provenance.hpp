// Provenance of a run (docs/host.md, "Output"): the run id, the tool's version and commit, the
// command line, the VP_data file and the checksum of each row used. Written into summary.json
// and as '#' comment lines at the head of every profile and tracer CSV, with the resolved deck.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro/input/deck.hpp"

namespace ver::hydro {

/// A VP_data row a run uses: its name, the line it starts at and the FNV-1a checksum of its
/// text (the row's lines without comment and blank lines, trailing blanks removed).
struct VpRow {
  std::string name;
  int line = 0;
  std::string checksum;  // 16 hex digits; empty when the row was not found
};

struct Provenance {
  std::string run_id;        // set by run_deck: new for a fresh run, the dump's when resumed
  std::string version;       // of the tool (empty: "unknown")
  std::string commit;        // git commit of the build (empty: "unknown")
  std::string command_line;  // as the tool was called (empty: not from the command line)
  std::string vp_data;       // the VP_data file of the VER / P-alpha rows (empty: none)
  std::vector<VpRow> rows;   // filled by run_deck from vp_data and the deck
};

/// 16 hex digits from the clock, the process id and a random device: unique per run.
std::string new_run_id();

/// The rows named by the deck's VER matep lines and P-alpha eos lines, looked up in `vp_data`.
std::vector<VpRow> vp_rows(const Deck& deck, const std::filesystem::path& vp_data);

/// The '#' comment lines of a CSV head: run id, version, command line, VP_data rows, then the
/// resolved deck (one "# deck| LINE" per line of `resolved`).
std::string provenance_comment(const Provenance& p, const std::string& resolved);

}  // namespace ver::hydro
