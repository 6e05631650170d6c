#include "driver_stub/hydro/summary.hpp"

#include "driver_stub/hydro/diagnostics.hpp"
#include "driver_stub/hydro/json_writer.hpp"

namespace ver::hydro {

std::string summary_json(const Hydro& h, const RunBook& book, double wall_seconds,
                         const std::string& status) {
  const State& s = h.state;
  const BalanceReport b = balance(h);
  Json j;
  j.begin_object();
  j.string("deck", h.deck.file);
  j.string("title", h.deck.title);
  j.string("mode", h.deck.control.mode == Mode::kEulerian ? "eulerian" : "lagrangian");
  j.string("status", status);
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
  j.number("relative_error", b.energy_error);
  j.end_object();
  j.begin_object("ver_hooks");
  j.integer("block_calls", s.counters.hook_calls);
  j.integer("cells", s.counters.hook_cells);
  j.integer("newton_iterations", s.counters.newton_iterations);
  j.integer("newton_max", s.counters.newton_max);
  j.end_object();
  bool has_ver = false;
  for (const auto& m : h.materials) has_ver = has_ver || m.eos == EosKind::kVer;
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
  j.end_object();
  return j.text();
}

}  // namespace ver::hydro
