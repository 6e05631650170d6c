// One step of the material point at a given velocity gradient D over dt (model units):
//   rho_{n+1} = rho_n exp(-tr D dt); update_cell (the kernel the hook calls); the energy update
//   (energy_update.hpp) with the EOS energy form at n+1 and the updated extra variables; then the
//   post-EOS store RHOO = rho_{n+1}, ENT = S_{n+1} for the next step.
#pragma once

#include <string>

#include "driver_stub/point/path.hpp"
#include "driver_stub/point/state.hpp"
#include "ep_module/update.hpp"

namespace ver::point {

/// What a step needs besides the state: the kernel's constants and levels, the driver's controls.
struct Model {
  UpdateConstants k;
  ModelLevels levels;
  SolveControl solve;
  double p_ambient = 0.0;  // GPa, floor of the stress scale
  double poisson = 0.25;   // solid's Poisson ratio: first guess of the uniaxial-stress lateral rate
};

Model make_model(const Material& m, const ModelLevels& levels, const SolveControl& solve);

enum class StepStatus : int {
  kOk = 0,
  kKernelFailed = 1,  // update_cell returned a failure status
  kEosFailed = 2,     // the energy form at n+1 could not be evaluated
  kEnergyNoConvergence = 3,
  kControlNoConvergence = 4,  // the lateral-stress or pressure condition was not met
  kOutOfRange = 5,            // non-finite result or theta outside (0, 1)
};

std::string_view name(StepStatus status);

struct StepResult {
  StepStatus status = StepStatus::kOk;
  PointState next;
  CellResult cell;
  double dt = 0.0;  // 10 us
  int energy_iterations = 0;
  int control_iterations = 0;  // kernel calls spent solving the lateral / volumetric rate
  bool eos_unstable = false;   // the n+1 state has (dp/drho)_S <= 0
  std::string message;         // for a failure
  bool ok() const { return status == StepStatus::kOk; }
};

StepResult advance(const Model& model, const PointState& n, const Sym6& D, double dt);

}  // namespace ver::point
