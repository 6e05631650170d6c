#include "driver_stub/hydro2d/run/run2d.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/output/run_folder.hpp"
#include "driver_stub/hydro/output/schedule.hpp"
#include "driver_stub/hydro2d/cycle/balance2d.hpp"
#include "driver_stub/hydro2d/cycle/cycle2d.hpp"
#include "driver_stub/hydro2d/output/restart2d.hpp"
#include "driver_stub/hydro2d/output/series2d.hpp"
#include "driver_stub/hydro2d/output/timing2d.hpp"

namespace ver::hydro2d {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const char* side_name(Boundary2d b) {
  switch (b) {
    case Boundary2d::kAxis:
      return "axis";
    case Boundary2d::kWall:
      return "wall";
    case Boundary2d::kFree:
      return "free";
    case Boundary2d::kTransmissive:
      return "transmissive";
    case Boundary2d::kInflow:
      return "inflow";
  }
  return "?";
}

/// A number, or null when it is not finite (JSON has no NaN).
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

/// The 1D host's provenance object (docs/host.md, "Output").
Json provenance_json(const hydro::Provenance& p) {
  Json j;
  j["version"] = p.version.empty() ? "unknown" : p.version;
  j["commit"] = p.commit.empty() ? "unknown" : p.commit;
  j["command_line"] = p.command_line;
  j["vp_data"] = p.vp_data;
  Json rows = Json::array();
  for (const auto& r : p.rows)
    rows.push_back({{"name", r.name}, {"line", r.line}, {"fnv1a", r.checksum}});
  j["vp_rows"] = rows;
  return j;
}

/// What the summary says of the run besides the host's state.
struct RunRecord {
  std::string status;
  const Series2d* series = nullptr;
  std::string dump;     // the dump to resume from ("" when none)
  std::string resumed;  // the dump this run was resumed from ("" when none)
  double wall_seconds = 0.0;
};

std::string summary2d(const Deck2d& d, const Host2d& h, const hydro::Provenance& prov,
                      const RunRecord& run) {
  const double wall_seconds = run.wall_seconds;
  const State2d& s = h.state;
  const Setup2d& u = h.setup;
  Json j;
  j["run_id"] = prov.run_id;
  j["host"] = "2d";
  j["deck"] = d.deck.file;
  j["title"] = d.deck.title;
  j["deck_hash"] = fmt::format("{:016x}", d.deck.hash);
  j["status"] = run.status;
  j["geometry"] = u.geometry == Geometry::kAxisymmetric ? "rz" : "planar";
  j["mode"] = h.setup.control.eulerian ? "eulerian" : "lagrangian";
  j["mesh"] = {{"r0", u.r0},
               {"r1", u.r1},
               {"z0", u.z0},
               {"z1", u.z1},
               {"nr", u.nr},
               {"nz", u.nz},
               {"cells", s.mesh.cells()}};
  j["sides"] = {{"rlow", side_name(u.sides[0])},
                {"rhigh", side_name(u.sides[1])},
                {"zlow", side_name(u.sides[2])},
                {"zhigh", side_name(u.sides[3])}};
  Json mats = Json::array();
  for (const auto& m : h.materials)
    mats.push_back({{"name", m.name}, {"kind", std::string(m.model->kind())}});
  j["materials"] = mats;
  j["t"] = s.t;
  j["tstop"] = d.deck.control.tstop;
  j["cycles"] = s.cycle;
  j["wall_time_s"] = wall_seconds;
  j["cycles_per_second"] = wall_seconds > 0.0 ? static_cast<double>(s.cycle) / wall_seconds : 0.0;
  j["threads"] = h.pool ? h.pool->threads() : 1;
  j["dt_min"] = s.counters.dt_min;
  j["dt_max"] = s.counters.dt_max;
  j["retries"] = s.counters.retries;
  const Totals2d t = totals(s);
  j["mass"] = {{"initial", s.initial_mass},
               {"final", t.mass},
               {"relative_change", number((t.mass - s.initial_mass) / s.initial_mass)}};
  j["energy"] = {{"initial", s.initial_energy},
                 {"internal", t.internal},
                 {"kinetic", t.kinetic},
                 {"boundary_work", s.balance.boundary_work},
                 {"removed", s.balance.energy_removed},
                 {"relative_error", number(energy_error(s))}};
  j["hook_calls"] = s.counters.hook_calls;
  j["hook_cells"] = s.counters.hook_cells;
  j["newton_iterations"] = s.counters.newton_iterations;
  j["newton_max"] = s.counters.newton_max;
  bool theta = false;
  for (const auto& m : h.materials) theta = theta || m.model->tracks_theta();
  if (theta) j["theta"] = {{"min", s.counters.theta_min}, {"max", s.counters.theta_max}};
  if (h.setup.control.eulerian)
    j["remap"] = {{"cuts", h.remap_totals.cuts},
                  {"cut_failures", h.remap_totals.cut_failures},
                  {"first_order_faces", h.remap_totals.first_order_faces},
                  {"mfmin", h.setup.control.mf_min},
                  {"discards", h.remap_totals.discards},
                  {"discarded_mass", h.remap_totals.discarded_mass},
                  {"discarded_energy", h.remap_totals.discarded_energy}};
  const Series2d& series = *run.series;
  Json out = Json::array(), cells = Json::array(), tracers = Json::array();
  for (std::size_t k = 0; k < series.entries.size(); ++k) {
    out.push_back({{"file", series.entries[k].file}, {"t", series.entries[k].time}});
    cells.push_back(fmt::format("cells_{:04d}.csv", k));
  }
  j["vtk"] = out;
  j["pvd"] = series.stem + ".pvd";
  j["cells"] = cells;
  for (std::size_t k = 0; k < series.tracers.r.size(); ++k)
    tracers.push_back({{"file", fmt::format("tracer_{:02d}.csv", k + 1)},
                       {"r0", series.tracers.r_start[k]},
                       {"z0", series.tracers.z_start[k]}});
  j["tracers"] = tracers;
  j["resume_dump"] = run.dump;
  if (!run.resumed.empty()) j["resumed_from"] = run.resumed;
  j["provenance"] = provenance_json(prov);
  return j.dump(2) + "\n";
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
}

/// The materials' extra-variable keys (the VTK fields' names).
std::vector<std::vector<std::string>> extra_keys(const Host2d& h) {
  std::vector<std::vector<std::string>> keys;
  for (const auto& m : h.materials) {
    keys.emplace_back();
    for (const auto& v : m.vars) keys.back().push_back(v.key);
  }
  return keys;
}

/// The deck's tracers in the mesh of t = 0; a point no cell holds is the deck's error.
void place_tracers(const Deck2d& d, const Host2d& h, Tracers2d& tr) {
  const TracerSpec2d& spec = d.tracers;
  tr.interval = spec.interval > 0.0 ? spec.interval : d.deck.control.tstop / 1000.0;
  for (std::size_t k = 0; k < spec.r.size(); ++k) {
    try {
      add_tracer2d(h, tr, spec.r[k], spec.z[k]);
    } catch (const std::invalid_argument& e) {
      hydro::deck_fail(d.deck.file, spec.lines[k], "add", e.what());
    }
  }
}

fs::path dump_now(const Host2d& h, const Series2d& series, const fs::path& dir, std::FILE* log) {
  const fs::path file = dir / fmt::format("restart_{:08d}.dump", h.state.cycle);
  write_dump2d(h, series, file);
  if (log != nullptr)
    fmt::print(log, "restart dump {} at cycle {}, t = {:.6e} s\n", file.filename().string(),
               h.state.cycle, h.state.t);
  return file;
}

}  // namespace

Run2dOutcome run_deck2d(const Deck2d& d, Host2d& h, const Run2dOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  Series2d series;
  series.deck_hash = d.deck.hash;
  series.next_restart = d.deck.edit.restart_cycles;
  if (!o.resume.empty()) {
    read_dump2d(h, series, o.resume);
  } else {
    series.run_id = hydro::new_run_id();
    place_tracers(d, h, series.tracers);
  }
  hydro::prepare_run_folder(o.out_dir, series.run_id, o.force,
                            o.resume.empty() ? -1 : series.edits_done);
  hydro::Provenance prov = o.provenance;
  prov.run_id = series.run_id;
  prov.rows = hydro::vp_rows(d.deck, prov.vp_data);
  series.comment = hydro::provenance_comment(prov, "");
  series.extra_keys = extra_keys(h);
  series.deviators = true;
  const std::vector<double> times = hydro::output_times(d.deck);
  const int n_edits = static_cast<int>(times.size());
  const auto edit = [&] {
    const Edit2dFiles files = write_edit2d(h, series, o.out_dir);
    if (o.log != nullptr)
      fmt::print(o.log, "edit {} at t = {:.6e} s, cycle {}: {}\n", series.edits_done - 1, h.state.t,
                 h.state.cycle, files.vtk.filename().string());
  };
  if (o.log != nullptr)
    fmt::print(
        o.log, "ver run {}: 2D {} mode, {} x {} cells, {} materials, tstop {:.6e} s, run id {}{}\n",
        d.deck.file, h.setup.control.eulerian ? "eulerian" : "lagrangian", h.setup.nr, h.setup.nz,
        h.nmat(), d.deck.control.tstop, series.run_id,
        o.resume.empty()
            ? ""
            : fmt::format(", resumed at cycle {} from {}", h.state.cycle, o.resume.string()));
  Run2dOutcome outcome;
  std::string status = "completed";
  if (series.edits_done == 0) edit();
  const long progress = d.deck.control.progress, max_cycles = d.deck.control.max_cycles;
  const long restart_cycles = d.deck.edit.restart_cycles;
  while (series.edits_done < n_edits) {
    const double target = times[static_cast<std::size_t>(series.edits_done)];
    if (h.state.cycle >= max_cycles) {
      outcome.failed = true;
      outcome.message = fmt::format("{} cycles reached at t = {:.6e} s", max_cycles, h.state.t);
      break;
    }
    try {
      run_cycle2d(h, target);
    } catch (const CycleError2d& e) {
      outcome.failed = true;
      outcome.message = e.what();
      break;
    }
    after_cycle2d(h, series);
    if (o.log != nullptr && progress > 0 && h.state.cycle % progress == 0)
      fmt::print(o.log, "cycle {} t = {:.6e} s dt = {:.3e} s\n", h.state.cycle, h.state.t,
                 h.state.dt_prev);
    if (h.state.t >= target) edit();
    if (restart_cycles > 0 && h.state.cycle >= series.next_restart) {
      series.next_restart += restart_cycles;
      dump_now(h, series, o.out_dir, o.log);
      hydro::prune_dumps(o.out_dir, d.deck.edit.restart_keep);
    }
    outcome.interrupted = o.interrupt != nullptr && *o.interrupt != 0;
    const bool stop = outcome.interrupted || (o.stop_cycle > 0 && h.state.cycle >= o.stop_cycle);
    if (stop && series.edits_done < n_edits) {
      outcome.dump = dump_now(h, series, o.out_dir, o.log);
      status = outcome.interrupted ? "interrupted"
                                   : fmt::format("stopped at cycle {} (resume with --resume {})",
                                                 h.state.cycle, outcome.dump.string());
      break;
    }
  }
  if (outcome.failed) status = "failed: " + outcome.message;
  outcome.completed = series.edits_done == n_edits && !outcome.failed;
  if (outcome.completed) outcome.interrupted = false;
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.summary = o.out_dir / "summary.json";
  const RunRecord record{status, &series, outcome.dump.string(), o.resume.string(),
                         outcome.wall_seconds};
  write_text(outcome.summary, summary2d(d, h, prov, record));
  write_timing2d(o.out_dir / "timing.json", h, outcome.wall_seconds);
  if (o.log != nullptr)
    fmt::print(o.log, "ver run: {} after {} cycles, {:.2f} s wall; energy balance {:.2e}; {}{}\n",
               outcome.completed     ? "completed"
               : outcome.failed      ? "FAILED"
               : outcome.interrupted ? "interrupted"
                                     : "stopped",
               h.state.cycle, outcome.wall_seconds, energy_error(h.state), outcome.summary.string(),
               outcome.dump.empty()
                   ? ""
                   : fmt::format("; resume with --resume {}", outcome.dump.string()));
  return outcome;
}

}  // namespace ver::hydro2d
