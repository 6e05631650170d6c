// Equilibrium states of the mixture at given density and energy (docs/model.md section 2,
// report 5.2):
//  - PTE: pressure and temperature equilibrium (p1 = p2, T1 = T2), theta and chi free;
//  - PE:  pressure equilibrium at a given entropy split chi: Pi0 = 0 (eq. 8: p2 - p1 minus the
//         solid's strain-energy term), theta free, S from the energy.
// Both are bracketed one-dimensional solves in theta; the extra variables of the result hold
// the equilibrium theta (and chi for PTE).
#pragma once

#include "eos_module/mixture.hpp"

namespace ver::eos {

struct EquilibriumPoint {
  EosStatus status = EosStatus::kOk;
  int iterations = 0;  // outer iterations (each PE iteration also runs an entropy solve)
  MixtureIsv isv;      // the input extra variables with the equilibrium theta (and chi)
  MixturePoint state;  // the full state at the equilibrium
};

/// PTE at (rho, e) for gas mass fraction c, with zero strains.
EquilibriumPoint pte_state(const MixtureConstants& k, double rho, double e, double c,
                           const SolverOptions& options = {});

/// PE at (rho, e) with c, chi and the strains of `isv` (its theta is ignored).
EquilibriumPoint pe_state(const MixtureConstants& k, double rho, double e, const MixtureIsv& isv,
                          const SolverOptions& options = {});

}  // namespace ver::eos
