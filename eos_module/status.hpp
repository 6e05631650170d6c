// Outcome codes of the EOS evaluations and solvers.
#pragma once

namespace ver::eos {

enum class EosStatus : int {
  kOk = 0,
  kBadInput = 1,             // NaN / Inf argument or non-positive density / temperature
  kFractionOutOfRange = 2,   // c or theta outside (0, 1)
  kBelowColdCurve = 3,       // energy below the zero-temperature limit: no entropy gives it
  kNoConvergence = 4,        // iteration cap reached
  kImaginarySoundSpeed = 5,  // (dp/drho)_S <= 0: the state is mechanically unstable (tension)
  kNoEquilibrium = 6,        // no equilibrium state exists for the given (rho, e)
  kOutOfRange = 7,           // a phase temperature or derivative under/overflows double range
};

/// A sentence for messages.
const char* describe(EosStatus status);

/// A short snake_case name for tables and CSV columns ("ok", "below_cold_curve", ...).
const char* name(EosStatus status);

/// Controls of every Newton / bracketing iteration in the EOS.
struct SolverOptions {
  double tolerance = 1e-13;  // relative residual (energy, temperature or pressure)
  int max_iterations = 60;
};

}  // namespace ver::eos
