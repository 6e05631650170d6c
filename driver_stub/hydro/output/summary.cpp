#include "driver_stub/hydro/output/summary.hpp"

#include <limits>

#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/output/json_writer.hpp"

namespace ver::hydro {

namespace {

void clock_object(Json& j, const std::string& name, const WallClock& c) {
  j.begin_object(name);
  j.integer("calls", c.calls);
  j.integer("cells", c.cells);
  j.number("wall_time_s", c.seconds);
  j.number("cpu_time_s", c.cpu_seconds);
  j.number("ns_per_cell", c.ns_per_cell());
  j.number("cpu_ns_per_cell",
           c.cells > 0 ? 1e9 * c.cpu_seconds / static_cast<double>(c.cells) : 0.0);
  j.end_object();
}

}  // namespace

std::string timing_json(const Hydro& h, double wall_seconds) {
  const State& s = h.state;
  Json j;
  j.begin_object();
  j.string("deck", h.deck.file);
  j.integer("threads", h.deck.control.threads);
  j.integer("cells", s.cells);
  j.integer("cycles", s.cycle);
  j.number("wall_time_s", wall_seconds);
  const double updates = static_cast<double>(s.cells) * static_cast<double>(s.cycle);
  j.number("cell_updates", updates);
  j.number("cell_updates_per_second", wall_seconds > 0.0 ? updates / wall_seconds : 0.0);
  j.begin_array("materials");
  for (int k = 0; k < h.nmat(); ++k) {
    const Material& m = h.materials[k];
    j.begin_object();
    j.string("name", m.name);
    if (const HookClocks* hooks = m.model->hook_clocks(); hooks != nullptr) {
      j.string("kind", std::string(m.model->kind()));
      j.integer("threads", m.model->threads());
      const HookClocks& c = *hooks;
      clock_object(j, "VERDRV", c.verdrv);
      clock_object(j, "VERSWP", c.verswp);
      clock_object(j, "EOSVEV", c.eosvev);
      clock_object(j, "EOSVES", c.eosves);
      clock_object(j, "VERSTO", c.versto);
      const double all = c.verdrv.seconds + c.verswp.seconds + c.eosvev.seconds + c.eosves.seconds +
                         c.versto.seconds;
      const double cpu = c.verdrv.cpu_seconds + c.verswp.cpu_seconds + c.eosvev.cpu_seconds +
                         c.eosves.cpu_seconds + c.versto.cpu_seconds;
      const auto cycles = static_cast<double>(c.verdrv.cells);
      j.number("wall_time_s", all);
      j.number("cpu_time_s", cpu);
      j.integer("cell_cycles", c.verdrv.cells);
      j.number("ns_per_cell_cycle", cycles > 0 ? 1e9 * all / cycles : 0.0);
      j.number("cpu_ns_per_cell_cycle", cycles > 0 ? 1e9 * cpu / cycles : 0.0);
    } else {
      j.string("kind", std::string(m.model->kind()));
      const WallClock& eos = h.clocks.eos[k];
      const WallClock& strength = h.clocks.strength[k];
      clock_object(j, "eos", eos);
      clock_object(j, "strength", strength);
      const double all = eos.seconds + strength.seconds;
      const double cpu = eos.cpu_seconds + strength.cpu_seconds;
      // one strength update per cell and cycle (without strength: not counted, null)
      const long cell_cycles = strength.cells;
      const double none = std::numeric_limits<double>::quiet_NaN();
      const auto cycles = static_cast<double>(cell_cycles);
      j.number("wall_time_s", all);
      j.number("cpu_time_s", cpu);
      j.integer("cell_cycles", cell_cycles);
      j.number("ns_per_cell_cycle", cell_cycles > 0 ? 1e9 * all / cycles : none);
      j.number("cpu_ns_per_cell_cycle", cell_cycles > 0 ? 1e9 * cpu / cycles : none);
    }
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.text();
}

namespace {

void provenance_object(Json& j, const SummaryRun& run) {
  const Provenance& p = run.provenance;
  j.begin_object("provenance");
  j.string("version", p.version.empty() ? "unknown" : p.version);
  j.string("commit", p.commit.empty() ? "unknown" : p.commit);
  j.string("command_line", p.command_line);
  j.string("vp_data", p.vp_data);
  j.begin_array("vp_rows");
  for (const auto& r : p.rows) {
    j.begin_object();
    j.string("name", r.name);
    j.integer("line", r.line);
    j.string("fnv1a", r.checksum);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  j.begin_array("deck_resolved");  // deck_resolved.in line by line ('$ default': defaulted)
  std::size_t pos = 0;
  while (pos < run.resolved_deck.size()) {
    const auto end = run.resolved_deck.find('\n', pos);
    j.string("", run.resolved_deck.substr(pos, end - pos));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  j.end_array();
}

}  // namespace

std::string summary_json(const Hydro& h, const RunBook& book, double wall_seconds,
                         const SummaryRun& run) {
  const std::string& status = run.status;
  const State& s = h.state;
  const BalanceReport b = balance(h);
  Json j;
  j.begin_object();
  j.string("deck", h.deck.file);
  j.string("title", h.deck.title);
  j.string("mode", h.deck.control.mode == Mode::kEulerian ? "eulerian" : "lagrangian");
  j.string("run_id", book.run_id);
  j.string("status", status);
  if (!run.resume_dump.empty()) j.string("resume_dump", run.resume_dump);
  j.integer("cells", s.cells);
  j.begin_array("materials");
  for (const auto& m : h.materials) j.string("", m.name);
  j.end_array();
  j.integer("cycles", s.cycle);
  j.number("time_s", s.t);
  j.number("tstop_s", h.deck.control.tstop);
  j.number("wall_time_s", wall_seconds);
  j.number("cycles_per_second",
           wall_seconds > 0.0 ? static_cast<double>(s.cycle) / wall_seconds : 0.0);
  j.begin_object("dt_s");
  j.number("min", s.counters.dt_min);
  j.number("max", s.counters.dt_max);
  j.end_object();
  j.integer("step_cuts", s.counters.retries);
  j.begin_object("mass_g_per_cm2");
  j.number("initial", s.initial_mass);
  j.number("final", b.now.mass);
  j.number("inflow", s.balance.mass_in);
  j.number("outflow", s.balance.mass_out);
  j.number("removed", s.balance.mass_removed);
  j.number("relative_error", b.mass_error);
  j.end_object();
  j.begin_object("energy_erg_per_cm2");
  j.number("initial", s.initial_energy);
  j.number("final_internal", b.now.internal);
  j.number("final_kinetic", b.now.kinetic);
  j.number("boundary_work", s.balance.boundary_work);
  j.number("inflow", s.balance.energy_in);
  j.number("outflow", s.balance.energy_out);
  j.number("removed", s.balance.energy_removed);
  j.number("remap_kinetic_loss", s.balance.remap_ke_loss);
  j.number("remap_kinetic_returned", s.balance.remap_ke_returned);
  j.number("remap_time_centring", s.balance.remap_centring);
  j.number("remap_lagrangian_work", s.balance.remap_lagrangian_work);
  j.number("relative_error", b.energy_error);
  j.end_object();
  j.begin_object("ver_hooks");
  j.integer("block_calls", s.counters.hook_calls);
  j.integer("cells", s.counters.hook_cells);
  j.integer("newton_iterations", s.counters.newton_iterations);
  j.integer("newton_max", s.counters.newton_max);
  j.end_object();
  bool has_ver = false;
  for (const auto& m : h.materials) has_ver = has_ver || m.model->tracks_theta();
  if (has_ver) {
    j.begin_object("theta");
    j.number("min", s.counters.theta_min);
    j.number("max", s.counters.theta_max);
    j.end_object();
  }
  j.begin_array("profiles");
  for (const auto& e : book.edits) {
    j.begin_object();
    j.string("file", e.file);
    j.number("t_s", e.t);
    j.integer("cycle", e.cycle);
    j.end_object();
  }
  j.end_array();
  j.integer("tracers", static_cast<long long>(h.tracers.x.size()));
  j.begin_array("range_warnings");  // docs/eos.md, range of the fit
  for (const auto& w : run.range_warnings) j.string("", w);
  j.end_array();
  provenance_object(j, run);
  j.end_object();
  return j.text();
}

}  // namespace ver::hydro
