// The energy update of one step: e_{n+1} = a - b p(e_{n+1}), where p(e) is the energy-form
// pressure at the new density and the new extra variables. Written out,
//   e_{n+1} = e_n + dt/2 [ (sigma:D/rho)_n + (s:D/rho)_{n+1} - p_{n+1} tr D / rho_{n+1} ],
// the trapezoidal rule for the stress power, so a = e_n + dt/2 [(sigma:D/rho)_n + (s:D/rho)_{n+1}]
// and b = dt tr D / (2 rho_{n+1}). Solved by Newton's method on r(e) = e - a + b p(e) with
// dp/de = (dp/dT)_rho / (de/dT)_rho; a step onto a state the EOS cannot evaluate is halved back.
#pragma once

#include "eos_module/mixture.hpp"

namespace ver::point {

struct EnergySolve {
  eos::MixturePoint point;  // the EOS state at the solution
  double e = 0.0;           // the solution e_{n+1}, (km/s)^2
  int iterations = 0;       // EOS evaluations
  bool converged = false;
};

/// `tolerance`: |change of e| <= tolerance * max(|e|, |a|, |b p|); `max_iterations`: cap.
EnergySolve solve_energy(const eos::MixtureConstants& k, double rho, const eos::MixtureIsv& isv,
                         double a, double b, double e_guess, double tolerance, int max_iterations,
                         const eos::SolverOptions& eos_options);

/// True for the EOS outcomes whose values are usable (ok; imaginary sound speed in tension).
bool usable(eos::EosStatus status);

}  // namespace ver::point
