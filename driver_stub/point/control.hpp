// The velocity gradient of one step for each path kind. Uniaxial strain and hydrostatic
// compression prescribe it; uniaxial stress solves the lateral rate x of D = diag(d, x, x) so that
// sigma22 = sigma33 = 0 at n+1, constant pressure solves x of D = diag(x, x, x) so that p at n+1
// is the target. Both solves are a safeguarded secant iteration that switches to Brent's method
// once the root is bracketed; each evaluation is a full step (kernel + energy update).
#pragma once

#include "driver_stub/point/path.hpp"
#include "driver_stub/point/step.hpp"

namespace ver::point {

/// One step from `n` over dt (10 us). `d`: the prescribed axial (hydrostatic: per-axis) rate,
/// 1/(10 us), signed; `p_target`: the pressure at n+1 for constant pressure, GPa.
StepResult controlled_step(const Model& model, const PointState& n, PathKind kind, double d,
                           double p_target, double dt);

}  // namespace ver::point
