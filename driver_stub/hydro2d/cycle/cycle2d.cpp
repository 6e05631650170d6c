#include "driver_stub/hydro2d/cycle/cycle2d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "driver_stub/hydro2d/cycle/lagrange2d.hpp"
#include "driver_stub/hydro2d/cycle/state_check2d.hpp"
#include "driver_stub/hydro2d/cycle/state_copy2d.hpp"
#include "driver_stub/hydro2d/cycle/thermo2d.hpp"
#include "driver_stub/hydro2d/remap/remap2d.hpp"

namespace ver::hydro2d {

namespace {

/// The remap's exterior of each edge from the side's boundary condition: the axis sweeps
/// nothing (its nodes stay on it), a wall's normal velocity is 0 (nothing crosses it either),
/// a free side lets void in, a transmissive one its edge cell's content, an inflow side its
/// inflow state (Work2d::inflow_edge).
hydro::BoundaryKind edge_kind(Boundary2d b) {
  switch (b) {
    case Boundary2d::kFree:
      return hydro::BoundaryKind::kFree;
    case Boundary2d::kTransmissive:
      return hydro::BoundaryKind::kTransmissive;
    case Boundary2d::kInflow:
      return hydro::BoundaryKind::kInflow;
    case Boundary2d::kAxis:
    case Boundary2d::kWall:
      break;
  }
  return hydro::BoundaryKind::kWall;
}

Remap2dOptions remap_options(const Host2d& h) {
  const Control2d& ctl = h.setup.control;
  Remap2dOptions o;
  o.vf_min = ctl.vf_min;
  o.mf_min = ctl.mf_min;
  o.debar = ctl.debar;
  o.lvira = ctl.lvira;
  o.pool = h.pool.get();
  for (int k = 0; k < 4; ++k) {
    const Boundary2d side = h.setup.sides[k];
    if (side == Boundary2d::kInflow)
      o.edges[k] = h.work.inflow_edge[k];
    else
      o.edges[k].kind = edge_kind(side);
  }
  return o;
}

void add_report(Remap2dReport& sum, const Remap2dReport& r) {
  sum.cuts += r.cuts;
  sum.cut_iterations_max = std::max(sum.cut_iterations_max, r.cut_iterations_max);
  sum.cut_failures += r.cut_failures;
  sum.most_negative_loss = std::min(sum.most_negative_loss, r.most_negative_loss);
  sum.first_order_faces += r.first_order_faces;
  sum.lvira_iterations_max = std::max(sum.lvira_iterations_max, r.lvira_iterations_max);
  sum.lvira_unconverged += r.lvira_unconverged;
  sum.discards += r.discards;
  sum.discarded_mass += r.discarded_mass;
  sum.discarded_energy += r.discarded_energy;
}

Failure2d attempt(Host2d& h, double dt, Remap2dReport& remap) {
  const long cells = h.state.mesh.cells();
  {
    const hydro::ScopedClock clock(h.clocks.lagrange, cells);
    if (Failure2d f = lagrange_step(h, dt); f.failed) return f;
  }
  if (h.setup.control.eulerian) {
    const hydro::ScopedClock clock(h.clocks.remap, cells);
    remap = remap2d(h.state, h.materials, remap_options(h), h.remap_work);
    if (remap.failure.failed) return remap.failure;
  }
  {
    const hydro::ScopedClock clock(h.clocks.thermo, cells);
    if (Failure2d f = finish_thermo2d(h); f.failed) return f;
  }
  return check_state2d(h);
}

}  // namespace

CycleReport2d run_cycle2d(Host2d& h, double t_target) {
  CycleReport2d report;
  {
    const hydro::ScopedClock clock(h.clocks.timestep, h.state.mesh.cells());
    report.step = choose_dt2d(h, t_target);
  }
  copy_state2d(h.snapshot, h.state, h.pool.get());
  double dt = report.step.dt;
  Failure2d fail;
  Remap2dReport remap;
  for (int a = 0; a <= h.setup.control.retries; ++a) {
    report.attempts = a + 1;
    h.t_calls = dt >= t_target - h.snapshot.t ? t_target : h.snapshot.t + dt;  // the step's end
    fail = attempt(h, dt, remap);
    if (!fail.failed) break;
    const long retries = h.state.counters.retries + 1;
    copy_state2d(h.state, h.snapshot, h.pool.get());
    h.state.counters.retries = retries;
    dt *= 0.25;
  }
  State2d& s = h.state;
  if (fail.failed) {
    const int c = std::max(fail.cell, 0);
    const int i = c % s.mesh.nr, j = c / s.mesh.nr;
    throw CycleError2d(fmt::format(
        "cycle {} at t = {:.6e} s failed {} times (last dt = {:.3e} s): cell ({}, {}){}{}: {}",
        s.cycle + 1, s.t, report.attempts, 4.0 * dt, i, j, fail.material >= 0 ? ", material " : "",
        fail.material >= 0 ? h.setup.materials[fail.material].name : std::string(), fail.reason));
  }
  if (h.setup.control.eulerian) add_report(h.remap_totals, remap);
  report.step.dt = dt;
  const double t0 = h.snapshot.t;
  s.t = dt >= t_target - t0 ? t_target : t0 + dt;
  s.cycle += 1;
  s.dt_prev = dt;
  s.counters.dt_min = s.counters.dt_min > 0.0 ? std::min(s.counters.dt_min, dt) : dt;
  s.counters.dt_max = std::max(s.counters.dt_max, dt);
  return report;
}

void advance2d(Host2d& h, double t_end, long max_cycles) {
  while (h.state.t < t_end) {
    if (h.state.cycle >= max_cycles)
      throw CycleError2d(fmt::format("{} cycles reached at t = {:.6e} s before t = {:.6e} s",
                                     max_cycles, h.state.t, t_end));
    run_cycle2d(h, t_end);
  }
}

}  // namespace ver::hydro2d
