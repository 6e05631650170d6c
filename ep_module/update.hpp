// The Lagrangian constitutive update of one cell (docs/model.md section 3; the report's VERDRV,
// VERSIG, VEREXD, VERRLX): compaction and heat exchange by backward Euler, then the elastic trial
// and the implicit stress return of the solid. Model units throughout; stress positive in tension.
#pragma once

#include <array>

#include "eos_module/deviator.hpp"
#include "ep_module/compaction.hpp"
#include "ep_module/heat_exchange.hpp"
#include "ep_module/material.hpp"
#include "ep_module/model_levels.hpp"
#include "ep_module/strength.hpp"
#include "isv/state.hpp"

namespace ver {

/// Symmetric tensor in the ABI's 6-component order 11, 22, 33, 12, 23, 31.
using Sym6 = std::array<double, 6>;

// CeIsv, the 15 CE extra variables (eos::MixtureIsv's 13, then rho_old and S_old), is
// generated from the table isv/table.hpp into isv/state.hpp.

struct CellInput {
  Sym6 D{};              // half-step symmetric velocity gradient, 1/(10 us)
  double dt = 0.0;       // 10 us
  double rho_new = 0.0;  // density at n+1, g/cm3
  double p_old = 0.0;    // mixture pressure at n, GPa (selects tension constants, theta0(p))
};

enum class UpdateStatus : int {
  kOk = 0,
  kBadInput = 1,       // non-finite or out-of-range argument (dt < 0, rho <= 0, ...)
  kEosFailure = 2,     // the state at n+1 could not be evaluated
  kNoConvergence = 3,  // an iteration hit its cap
};

const char* describe(UpdateStatus status);

struct CellResult {
  UpdateStatus status = UpdateStatus::kOk;
  Sym6 s{};                         // mixture stress deviator at n+1, GPa
  double usm = 0.0;                 // uniaxial-strain modulus rho c_L^2 at n+1, GPa
  double entropy_production = 0.0;  // dS of eq. 20 over the step, (km/s)^2/K (>= 0)
  double dS_compaction = 0.0;       // its three parts: psi Pi0 dt / T
  double dS_heat = 0.0;             //                  omega Psi dt / T
  double dS_strength = 0.0;         //                  (1-theta) phi2 : s2 dt / (rho T)
  int compaction_iterations = 0;    // full model: the coupled Newton's steps (plus the fallback's)
  int heat_iterations = 0;          // Newton steps in ln(T1/T2) (the coupled solve's r solves too)
  int strength_iterations = 0;
  int fallbacks = 0;  // the solves in which the coupled Newton did not converge (the nested ran)
  int entropy_iterations = 0;  // the solves of steps 1-4, one per trial entropy of the frame
  int frame_fallbacks = 0;     // 1 when the frame's entropy solve failed and S_n was used
  double S_frame = 0.0;        // the frame's entropy, (km/s)^2/K (S_n + what the step produced)
};

/// Constants of the update derived once per material.
struct UpdateConstants {
  eos::MixtureConstants eos;
  StrengthConstants strength;      // eq. 15, 17
  CompactionConstants compaction;  // eq. 23
  HeatExchangeConstants heat;      // eq. 18
};

UpdateConstants update_constants(const Material& m);

/// One cell: `isv` holds the 15 CE variables at n on entry and at n+1 on return (RHOO and ENT
/// are left for the post-EOS store). Never throws; a failure leaves `isv` unchanged.
CellResult update_cell(const UpdateConstants& k, const ModelLevels& levels, const CellInput& in,
                       CeIsv& isv);

}  // namespace ver
