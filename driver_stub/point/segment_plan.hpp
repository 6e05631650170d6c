// What a segment means from the state it starts in, in model units: the signed prescribed rate,
// its length in time, the time left to its end from any state, and the pressure target.
#pragma once

#include <optional>
#include <string>

#include "driver_stub/point/path.hpp"
#include "driver_stub/point/state.hpp"

namespace ver::point {

struct SegmentPlan {
  Segment segment;
  double d = 0.0;        // prescribed axial (hydrostatic: per-axis) rate, 1/(10 us), signed
  double length = 0.0;   // expected duration, 10 us
  double t_start = 0.0;  // 10 us
  double p_start = 0.0;  // GPa (constant pressure ramps from it)
  double ramp = 0.0;     // 10 us
  double target = 0.0;   // end value in model units (10 us for a duration, g/cm3, log strain)

  /// Time left to the segment's end from `s`, 10 us (<= 0 when it is reached).
  double remaining(const PointState& s) const;
  /// Target pressure at time t (constant pressure only), GPa.
  double pressure_at(double t) const;
};

/// The plan of `segment` from `start`; nullopt and `error` (naming file, line and key) when the
/// end cannot be reached from there (already at the target).
std::optional<SegmentPlan> plan_segment(const Segment& segment, const PointState& start,
                                        std::string_view file, std::string& error);

}  // namespace ver::point
