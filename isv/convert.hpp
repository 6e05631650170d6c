// One cell's extra variables between the host's column (host units, the ABI order of
// SPEC section 4) and the C++ structs of the core (model units). Inline: these run in the
// per-cell loops of the block hooks and neither allocate nor branch on strings.
//
// Only chi and the entropy at the start of the cycle carry a unit that differs between the
// two systems (specific entropy: erg/(g eV) vs (km/s)^2/K); strains, concentrations and
// densities are copied unchanged.
#pragma once

#include <cmath>

#include "eos_module/mixture.hpp"
#include "ep_module/update.hpp"
#include "isv/host_units.hpp"
#include "isv/layout.hpp"

namespace ver::isv {

/// The 13 thermodynamic values (EOS group, or the first 13 of the CE group) -> model units.
inline eos::MixtureIsv load_thermo(const double* col) {
  eos::MixtureIsv m;
  for (std::size_t j = 0; j < 5; ++j) {
    m.e[j] = col[ce::kE + j];
    m.lambda[j] = col[ce::kLambda + j];
  }
  m.c = col[ce::kC];
  m.theta = col[ce::kTheta];
  m.chi = col[ce::kChi] * host::kSpecificEntropy.to_model;
  return m;
}

/// The 15 CE values -> model units.
inline CeIsv load_ce(const double* col) {
  CeIsv v;
  for (std::size_t j = 0; j < 5; ++j) {
    v.e[j] = col[ce::kE + j];
    v.lambda[j] = col[ce::kLambda + j];
  }
  v.c = col[ce::kC];
  v.theta = col[ce::kTheta];
  v.chi = col[ce::kChi] * host::kSpecificEntropy.to_model;
  v.rho_old = col[ce::kRhoOld];
  v.S_old = col[ce::kSOld] * host::kSpecificEntropy.to_model;
  return v;
}

/// True when the 13 values that the Lagrangian update changes are all finite.
inline bool finite_thermo(const CeIsv& v) {
  bool ok = std::isfinite(v.c) && std::isfinite(v.theta) && std::isfinite(v.chi);
  for (std::size_t j = 0; j < 5; ++j)
    ok = ok && std::isfinite(v.e[j]) && std::isfinite(v.lambda[j]);
  return ok;
}

/// Writes the 13 values the Lagrangian update changes (RHOO and ENT belong to the post-EOS
/// store). chi keeps the host's bits when the update left it unchanged, so that a frozen chi
/// does not drift by the round-off of a unit round trip.
inline void store_ce(const CeIsv& before, const CeIsv& after, double* col) {
  for (std::size_t j = 0; j < 5; ++j) {
    col[ce::kE + j] = after.e[j];
    col[ce::kLambda + j] = after.lambda[j];
  }
  col[ce::kC] = after.c;
  col[ce::kTheta] = after.theta;
  if (after.chi != before.chi) col[ce::kChi] = after.chi * host::kSpecificEntropy.to_host;
}

}  // namespace ver::isv
