// Model levels: which physics a material carries (docs/model.md section 3; chosen per material by
// the optional VP_data keys of docs/vp_data.md). Each level is its own code path in the update.
#pragma once

#include "eos_module/status.hpp"

namespace ver {

enum class HeatExchange : int {
  kKinetic = 0,      // d chi/dt = -omega (eq. 5, 18), backward Euler
  kAdiabatic = 1,    // no exchange: chi is frozen
  kEquilibrium = 2,  // instantaneous temperature equilibrium: T1 = T2 after every step
};

enum class Compaction : int {
  kKinetic = 0,      // d theta/dt = -psi (eq. 4, 9, 23), backward Euler
  kEquilibrium = 1,  // instantaneous pressure equilibrium: Pi0 = 0 after every step
};

struct ModelLevels {
  bool strength = true;  // rate-sensitive strength of the solid (eq. 2, 3, 15)
  HeatExchange heat = HeatExchange::kKinetic;
  Compaction compaction = Compaction::kKinetic;
  // Kinetic compaction with kinetic heat exchange: one Newton system in (theta, r) (the nested
  // solve as its fallback); false runs the nested solve alone (a reference for tests and bench).
  bool coupled = true;
  // The kinetics at the frame's entropy, the step's end state (docs/update.md, VP_data FRAME = 1);
  // false (FRAME = 0, the default) solves them at S_n, the former frame: 2.4-4.4x cheaper.
  bool frame_entropy = false;
  eos::SolverOptions solver;  // tolerance and iteration cap of every iteration in the update
};

}  // namespace ver
