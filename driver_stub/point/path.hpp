// A homogeneous material-point path for `ver point`: a list of segments, each a kind of
// deformation (uniaxial strain, uniaxial stress, hydrostatic, constant pressure) with a rate and
// an end, plus the controls of the sub-stepping and of the iterations. User units: time in s,
// rates in 1/s, density g/cm3, pressure GPa; the integrator converts to model units.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ep_module/model_levels.hpp"

namespace ver::point {

enum class PathKind : int {
  kUniaxialStrain = 0,    // D = diag(d, 0, 0), d prescribed
  kUniaxialStress = 1,    // D = diag(d, x, x), d prescribed, x solved for sigma22 = sigma33 = 0
  kHydrostatic = 2,       // D = diag(d, d, d), d prescribed
  kConstantPressure = 3,  // D = diag(x, x, x), x solved for p = the target pressure
};

enum class EndKind : int {
  kDuration = 0,  // the segment lasts `end_value` seconds
  kDensity = 1,   // until rho = `end_value` g/cm3 (prescribed-rate uniaxial strain, hydrostatic)
  kStrain = 2,  // until the axial log strain eps11 = int D11 dt (from the path's start) is reached
};

/// One piece of the path.
struct Segment {
  PathKind kind = PathKind::kUniaxialStrain;
  /// Axial rate D11 (per axis for hydrostatic), 1/s. With a density or strain end it is a
  /// magnitude (> 0) and the end sets the direction; with a duration it is signed (< 0
  /// compresses; 0 holds the strain). Unused by constant pressure.
  double rate = 0.0;
  EndKind end = EndKind::kDuration;
  double end_value = 0.0;
  double pressure = 0.0;  // constant pressure: target p, GPa
  double ramp = 0.0;  // constant pressure: linear ramp from the segment's start p, s (0: a jump)
  int line = 0;       // line of the path file (0 when built from options)
};

/// Which quantity the step-doubling error test looks at.
enum class ControlVariable : int { kSigma11 = 0, kTheta = 1, kBoth = 2 };

/// Sub-steps: adaptive step doubling (fixed_dt == 0) or fixed steps.
struct StepControl {
  double tolerance = 1e-4;         // relative agreement of one full step and two half steps
  double global_tolerance = 1e-3;  // bound on the estimated global relative error (0: off)
  ControlVariable variable = ControlVariable::kBoth;
  double max_strain_step = 1e-3;  // cap of |D_prescribed| dt per step
  int min_steps = 50;         // at least this many steps per segment (cap dt = length/min_steps)
  double fixed_dt = 0.0;      // s; > 0: fixed steps of this size (the last one of a segment
                              // shortened to end exactly), no error control
  long max_steps = 10000000;  // cap of accepted steps over the path
};

/// Iterations of the driver itself (the kernel's are in ModelLevels::solver).
struct SolveControl {
  double energy_tolerance = 1e-14;  // relative, fixed point e_{n+1} = e_n + work(p(e_{n+1}))
  int energy_max_iterations = 50;
  double stress_tolerance = 1e-10;  // |sigma22| (uniaxial stress) or |p - target|, relative to
                                    // the stress scale max(|sigma11|, |p|, p0)
  int stress_max_iterations = 60;
};

/// Model levels asked for by the path (unset: the default of ModelLevels).
struct LevelChoice {
  std::optional<bool> strength;
  std::optional<HeatExchange> heat;
  std::optional<Compaction> compaction;
  std::optional<double> kernel_tolerance;
  std::optional<int> kernel_max_iterations;

  /// Applies the choices that are set on top of `base` (the material's levels from VP_data).
  ModelLevels apply(ModelLevels base) const;
};

struct Path {
  std::string source;  // file name, or "options"
  std::vector<Segment> segments;
  StepControl step;
  SolveControl solve;
  LevelChoice levels;
};

std::string_view name(PathKind kind);  // "uniaxial_strain", ...
std::optional<PathKind> path_kind_from(std::string_view word);
std::string_view name(EndKind end);  // "duration", "density", "strain"
std::string_view name(ControlVariable v);
std::optional<ControlVariable> control_variable_from(std::string_view word);
std::string_view name(HeatExchange h);
std::optional<HeatExchange> heat_exchange_from(std::string_view word);
std::string_view name(Compaction c);
std::optional<Compaction> compaction_from(std::string_view word);

/// Ends a segment kind accepts: all for uniaxial strain and hydrostatic; duration and strain for
/// uniaxial stress (its density is an outcome); duration only for constant pressure.
bool end_allowed(PathKind kind, EndKind end);

}  // namespace ver::point
