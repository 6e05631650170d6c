#include "driver_stub/point/integrator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/units.hpp"
#include "driver_stub/point/control.hpp"
#include "driver_stub/point/segment_plan.hpp"
#include "ep_module/diagnostic.hpp"

namespace ver::point {

namespace {

constexpr double kGrowBelow = 0.25;           // error/tolerance below which the next step doubles
constexpr double kFirstStepFraction = 0.125;  // first sub-step of a segment, fraction of the cap
constexpr double kMinStepFraction = 1e-13;    // smallest sub-step, fraction of the segment length
constexpr double kEndSlack = 1e-9;     // a step within this fraction of the end takes the rest
constexpr int kGlobalPasses = 5;       // pilot runs of the global error control, at most
constexpr double kGlobalSafety = 0.7;  // aim below the global tolerance by this factor
constexpr double kMaxShrink = 1e-3;    // the local tolerance shrinks at most 1000 times
constexpr double kMinShrink = 0.5;     // and at least twice per pass
constexpr double kLocalToleranceFloor = 1e-10;  // below it the pilot runs stop (reported)

/// The full steps of the accepted step-doubling pairs, per segment (10 us).
using StepGrid = std::vector<std::vector<double>>;

class Runner {
 public:
  Runner(const Model& model, const Path& path, const RowSink& sink, double tolerance,
         StepGrid* grid = nullptr)
      : model_(model), path_(path), sink_(sink), tolerance_(tolerance), grid_(grid) {}

  RunResult run(const PointState& start) {
    state_ = start;
    peak_sigma_ = std::abs(stress(state_)[0]);
    emit(nullptr, 0);
    for (std::size_t i = 0; i < path_.segments.size(); ++i) {
      std::string error;
      const std::optional<SegmentPlan> plan =
          plan_segment(path_.segments[i], state_, path_.source, error);
      if (!plan) return finish(error);
      if (grid_) grid_->emplace_back();
      if (!run_segment(*plan, static_cast<int>(i) + 1, error)) return finish(error);
      ends_.push_back(state_);
    }
    return finish("");
  }

  /// Runs the path on `grid` with single full steps (no control, no sink): the coarse
  /// trajectory of the global Richardson estimate. Fails when a step fails.
  RunResult replay(const PointState& start, const StepGrid& grid) {
    state_ = start;
    for (std::size_t i = 0; i < path_.segments.size() && i < grid.size(); ++i) {
      std::string error;
      const std::optional<SegmentPlan> plan =
          plan_segment(path_.segments[i], state_, path_.source, error);
      if (!plan) return finish(error);
      for (std::size_t k = 0; k < grid[i].size(); ++k) {
        const double rem = plan->remaining(state_);
        if (rem <= kEndSlack * plan->length) break;
        const double h = k + 1 == grid[i].size() ? rem : std::min(grid[i][k], rem);
        StepResult r = step(*plan, state_, h);
        if (!r.ok()) return finish(fmt::format("{}: {}", name(r.status), r.message));
        state_ = r.next;
        ++stats_.steps;
      }
      ends_.push_back(state_);
    }
    return finish("");
  }

  /// The states at the end of each segment of the last run or replay.
  const std::vector<PointState>& segment_ends() const { return ends_; }

 private:
  StepResult step(const SegmentPlan& plan, const PointState& from, double dt) const {
    const double p_target =
        plan.segment.kind == PathKind::kConstantPressure ? plan.pressure_at(from.t + dt) : 0.0;
    return controlled_step(model_, from, plan.segment.kind, plan.d, p_target, dt);
  }

  /// Disagreement of the full step and the two half steps, in units of the tolerance.
  double error_ratio(const PointState& full, const PointState& half) const {
    const double tol = tolerance_;
    double ratio = 0.0;
    const ControlVariable v = path_.step.variable;
    if (v != ControlVariable::kTheta) {
      const double sf = stress(full)[0], sh = stress(half)[0];
      const double floor = std::max(model_.p_ambient, 1e-3 * peak_sigma_);
      ratio = std::max(ratio, std::abs(sf - sh) / (tol * std::max(std::abs(sh), floor)));
    }
    if (v != ControlVariable::kSigma11) {
      const double th = half.isv.theta;
      ratio = std::max(ratio, std::abs(full.isv.theta - th) / (tol * std::min(th, 1.0 - th)));
    }
    return std::isfinite(ratio) ? ratio : std::numeric_limits<double>::infinity();
  }

  bool run_segment(const SegmentPlan& plan, int number, std::string& error) {
    const Segment& seg = plan.segment;
    const double fixed =
        units::convert(path_.step.fixed_dt, units::kTime, units::kSI, units::kModel);
    double cap = plan.length / path_.step.min_steps;
    if (plan.d != 0.0) cap = std::min(cap, path_.step.max_strain_step / std::abs(plan.d));
    double dt = fixed > 0.0 ? fixed : kFirstStepFraction * cap;
    const double dt_min = kMinStepFraction * plan.length;
    const auto where = [&] { return Diagnostic{path_.source, seg.line, "", ""}.format(); };
    std::string last_failure;
    while (true) {
      const double rem = plan.remaining(state_);
      if (rem <= kEndSlack * plan.length) return true;
      bool last = false;
      double h = fixed > 0.0 ? fixed : std::min(dt, cap);
      if (h >= rem * (1.0 - kEndSlack)) {
        h = rem;
        last = true;
      }
      if (stats_.steps + (fixed > 0.0 ? 1 : 2) > path_.step.max_steps) {  // never beyond the cap
        error = fmt::format("{}{} segment: the step cap max_steps = {} was reached at t = {} s",
                            where(), name(seg.kind), path_.step.max_steps, seconds(state_.t));
        return false;
      }
      if (fixed > 0.0) {
        StepResult r = step(plan, state_, h);
        if (!r.ok()) {
          error = fmt::format("{}{} segment: step at t = {} s failed: {}: {}", where(),
                              name(seg.kind), seconds(state_.t), name(r.status), r.message);
          return false;
        }
        accept(r, number);
        if (last) return true;
        continue;
      }
      const StepResult full = step(plan, state_, h);
      StepResult half1 = full.ok() ? step(plan, state_, 0.5 * h) : full;
      StepResult half2 = half1.ok() ? step(plan, half1.next, 0.5 * h) : half1;
      if (!full.ok() || !half2.ok()) {
        const StepResult& bad = full.ok() ? half2 : full;
        last_failure = fmt::format("{}: {}", name(bad.status), bad.message);
        ++stats_.rejected_failure;
      } else {
        const double ratio = error_ratio(full.next, half2.next);
        if (ratio <= 1.0) {
          if (grid_) grid_->back().push_back(h);
          accept(half1, number);
          accept(half2, number);
          if (last) return true;
          dt = ratio < kGrowBelow ? 2.0 * h : h;
          continue;
        }
        ++stats_.rejected_error;
        last_failure = fmt::format("full and half steps differ by {:.3g} x the tolerance", ratio);
      }
      dt = 0.5 * h;
      if (dt < dt_min) {
        error = fmt::format(
            "{}{} segment: the sub-step fell below {} s at t = {} s (rho = {} g/cm3, theta = {}); "
            "last failure: {}",
            where(), name(seg.kind), seconds(dt_min), seconds(state_.t), state_.rho,
            state_.isv.theta, last_failure);
        return false;
      }
    }
  }

  void accept(StepResult& r, int segment) {
    state_ = r.next;
    peak_sigma_ = std::max(peak_sigma_, std::abs(stress(state_)[0]));
    RunStats& s = stats_;
    ++s.steps;
    s.max_compaction_iterations =
        std::max(s.max_compaction_iterations, r.cell.compaction_iterations);
    s.max_heat_iterations = std::max(s.max_heat_iterations, r.cell.heat_iterations);
    s.max_strength_iterations = std::max(s.max_strength_iterations, r.cell.strength_iterations);
    s.max_energy_iterations = std::max(s.max_energy_iterations, r.energy_iterations);
    s.max_control_iterations = std::max(s.max_control_iterations, r.control_iterations);
    s.dt_min = std::min(s.dt_min, r.dt);
    s.dt_max = std::max(s.dt_max, r.dt);
    if (r.eos_unstable) ++s.eos_unstable_steps;
    s.min_entropy_production = std::min(s.min_entropy_production, r.cell.entropy_production);
    if (r.cell.entropy_production < 0.0) ++s.negative_entropy_steps;
    emit(&r, segment);
  }

  void emit(const StepResult* r, int segment) {
    if (!sink_) return;
    Row row;
    row.index = stats_.steps;
    row.segment = segment;
    row.state = &state_;
    row.step = r;
    sink_(row);
  }

  RunResult finish(std::string error) {
    RunResult r;
    r.ok = error.empty();
    r.error = std::move(error);
    r.stats = stats_;
    r.final_state = state_;
    return r;
  }

  static double seconds(double t) {
    return units::convert(t, units::kTime, units::kModel, units::kSI);
  }

  const Model& model_;
  const Path& path_;
  RowSink sink_;  // a copy: the pilot runs pass a temporary (nullptr)
  double tolerance_;
  StepGrid* grid_;
  PointState state_;
  RunStats stats_;
  double peak_sigma_ = 0.0;
  std::vector<PointState> ends_;
};

/// Relative difference of the fine (two half steps) and the coarse (full steps) trajectory at
/// the segment ends, on the controlled quantities: for a first-order scheme the fine
/// trajectory's global error is about the difference (Richardson: e_coarse = 2 e_fine).
double global_error(const Path& path, const Model& model, const std::vector<PointState>& fine,
                    const std::vector<PointState>& coarse) {
  if (fine.size() != coarse.size()) return std::numeric_limits<double>::infinity();
  double peak = 0.0;
  for (const PointState& f : fine) peak = std::max(peak, std::abs(stress(f)[0]));
  const double floor = std::max(model.p_ambient, 1e-3 * peak);
  double error = 0.0;
  const ControlVariable v = path.step.variable;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    if (v != ControlVariable::kTheta) {
      const double sf = stress(fine[i])[0], sc = stress(coarse[i])[0];
      error = std::max(error, std::abs(sf - sc) / std::max(std::abs(sf), floor));
    }
    if (v != ControlVariable::kSigma11) {
      const double th = fine[i].isv.theta;
      error = std::max(error, std::abs(coarse[i].isv.theta - th) / std::min(th, 1.0 - th));
    }
  }
  return std::isfinite(error) ? error : std::numeric_limits<double>::infinity();
}

}  // namespace

RunResult run_path_from(const Model& model, const PointState& start, const Path& path,
                        const RowSink& sink) {
  const StepControl& c = path.step;
  if (c.fixed_dt > 0.0 || c.global_tolerance <= 0.0)
    return Runner(model, path, sink, c.tolerance).run(start);
  // Global error control: a pilot run without output, the same grid again with full steps, and
  // the local tolerance tightened until the estimate is within the global tolerance; then the
  // run that writes its rows (deterministic: the pilot's trajectory again).
  double tolerance = c.tolerance;
  GlobalControl g;
  for (int attempt = 0;; ++attempt) {
    StepGrid grid;
    Runner pilot(model, path, nullptr, tolerance, &grid);
    RunResult fine = pilot.run(start);
    if (!fine.ok)  // the rows up to the failure are written, as without the control
      return sink ? Runner(model, path, sink, tolerance).run(start) : fine;
    Runner coarse(model, path, nullptr, tolerance);
    const RunResult replayed = coarse.replay(start, grid);
    const double error =
        replayed.ok ? global_error(path, model, pilot.segment_ends(), coarse.segment_ends())
                    : std::numeric_limits<double>::infinity();
    g.passes = attempt + 1;
    g.estimate = error;
    g.local_tolerance = tolerance;
    g.met = error <= c.global_tolerance;
    if (g.met || attempt + 1 >= kGlobalPasses || tolerance <= kLocalToleranceFloor) {
      RunResult r = sink ? Runner(model, path, sink, tolerance).run(start) : std::move(fine);
      r.stats.global = g;
      return r;
    }
    // the fine trajectory's error goes as the square root of the local tolerance (local
    // control of a first-order scheme: N ~ tol^-1/2 steps of error tol each)
    const double shrink = std::isfinite(error)
                              ? std::pow(kGlobalSafety * c.global_tolerance / error, 2.0)
                              : kMaxShrink;
    tolerance =
        std::max(kLocalToleranceFloor, tolerance * std::clamp(shrink, kMaxShrink, kMinShrink));
  }
}

RunResult run_path(const Material& m, const Path& path, const RowSink& sink) {
  const ModelLevels levels = path.levels.apply(m.options.levels);
  std::string error;
  const std::optional<PointState> start = initial_state(m, levels, error);
  if (!start) {
    RunResult r;
    r.error = error;
    return r;
  }
  const Model model = make_model(m, levels, path.solve);
  return run_path_from(model, *start, path, sink);
}

}  // namespace ver::point
