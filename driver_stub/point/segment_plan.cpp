#include "driver_stub/point/segment_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/units.hpp"
#include "ep_module/diagnostic.hpp"

namespace ver::point {

namespace {

double model_rate(double per_second) {
  return units::convert(per_second, units::kStrainRate, units::kSI, units::kModel);
}

double model_time(double seconds) {
  return units::convert(seconds, units::kTime, units::kSI, units::kModel);
}

/// tr D / d: how many axes the prescribed rate acts on.
double axes(PathKind kind) {
  return kind == PathKind::kHydrostatic ? 3.0 : 1.0;
}

}  // namespace

double SegmentPlan::remaining(const PointState& s) const {
  switch (segment.end) {
    case EndKind::kDuration:
      return t_start + target - s.t;
    case EndKind::kDensity:  // rho_target = rho exp(-tr D dt)
      return std::log(s.rho / target) / (axes(segment.kind) * d);
    case EndKind::kStrain:
      return (target - s.strain[0]) / d;
  }
  return 0.0;
}

double SegmentPlan::pressure_at(double t) const {
  if (ramp <= 0.0) return segment.pressure;
  const double f = std::clamp((t - t_start) / ramp, 0.0, 1.0);
  return p_start + (segment.pressure - p_start) * f;
}

std::optional<SegmentPlan> plan_segment(const Segment& segment, const PointState& start,
                                        std::string_view file, std::string& error) {
  SegmentPlan p;
  p.segment = segment;
  p.t_start = start.t;
  p.p_start = start.eos.mix.p;
  p.ramp = model_time(segment.ramp);
  const double magnitude = std::abs(model_rate(segment.rate));
  const auto fail = [&](std::string_view key, std::string message) {
    error =
        Diagnostic{std::string(file), segment.line, std::string(key), std::move(message)}.format();
    return std::nullopt;
  };
  switch (segment.end) {
    case EndKind::kDuration:
      p.target = model_time(segment.end_value);
      p.length = p.target;
      p.d = model_rate(segment.rate);
      break;
    case EndKind::kDensity: {
      p.target = segment.end_value;
      const double ln_ratio = std::log(p.target / start.rho);
      if (!(std::abs(ln_ratio) > 1e-14))
        return fail("density", fmt::format("the density is already {} g/cm3 at the segment's start",
                                           start.rho));
      p.d = ln_ratio > 0.0 ? -magnitude : magnitude;  // compress towards a higher density
      p.length = std::abs(ln_ratio) / (axes(segment.kind) * magnitude);
      break;
    }
    case EndKind::kStrain: {
      p.target = segment.end_value;
      const double delta = p.target - start.strain[0];
      if (!(std::abs(delta) > 1e-14))
        return fail("strain",
                    fmt::format("the axial log strain is already {} at the segment's start",
                                start.strain[0]));
      p.d = delta > 0.0 ? magnitude : -magnitude;
      p.length = std::abs(delta) / magnitude;
      break;
    }
  }
  if (!(p.length > 0.0) || !std::isfinite(p.length))
    return fail(name(segment.end), "the segment has no positive, finite length in time");
  return p;
}

}  // namespace ver::point
