// The two-phase mixture EOS (report eq. 6-8) and its energy and temperature forms.
#pragma once

#include "eos_module/constants.hpp"
#include "eos_module/deviator.hpp"
#include "eos_module/potential.hpp"
#include "eos_module/status.hpp"
#include "isv/state.hpp"

namespace ver::eos {

// eos::MixtureIsv, the 13 thermodynamic extra variables of the EOS group (e, c, theta, chi,
// lambda), is generated from the table isv/table.hpp into isv/state.hpp.

/// Phase variables of eq. 6 at mixture density rho and entropy S.
struct PhaseSplit {
  double rho1 = 0.0, rho2 = 0.0;  // phase densities
  double S1 = 0.0, S2 = 0.0;      // phase specific entropies
  Deviator5 e2{};                 // specific strain deviator of the solid
  double q2 = 0.0;                // e2_ij e2_ij
};

PhaseSplit split(double rho, double S, const MixtureIsv& isv);

/// A fully evaluated mixture state.
struct MixturePoint {
  EosStatus status = EosStatus::kOk;
  int iterations = 0;  // Newton iterations of the entropy solve (0 for a direct evaluation)
  double rho = 0.0;
  double e = 0.0;
  double S = 0.0;
  Thermo mix;       // p, T, (frozen) cs2 and the four host derivatives
  double cs = 0.0;  // sqrt(cs2), 0 when cs2 <= 0
  PhaseSplit phases;
  Thermo gas, solid;  // phase states: p1, T1, p2 (shear energy included), T2, ...
  double G2 = 0.0;    // shear modulus of the solid at rho2
  Deviator5 s2{};     // solid stress deviator 2 G2 rho2 e2_ij (eq. 13)
  double Pi0 = 0.0;   // (p2 - p1 - s2_ij rho2 e2_ij) / rho (eq. 8), drives compaction
  double Psi = 0.0;   // (T1 - T2) / 2 (eq. 8), drives heat exchange
};

/// The thermodynamic forces of eq. 8 and the phase states behind them, without derivatives:
/// what the kinetics of the constitutive update evaluate many times per cell.
struct Forces {
  EosStatus status = EosStatus::kOk;
  double T1 = 0.0, T2 = 0.0;
  double p1 = 0.0, p2 = 0.0;  // p2 with the shear-energy term
  double work = 0.0;          // s2_ij rho2 e2_ij = 2 G2 rho2^2 q2
  double dp2_dT2 = 0.0;       // gamma0 rho2 cvs: p2 is linear in T2 at fixed rho2
  double Pi0 = 0.0;           // (p2 - p1 - work) / rho
  double Psi = 0.0;           // (T1 - T2) / 2
  // The part of rho dPi0/dtheta (at fixed chi, S and rho2^2 q2: the update's frame, where
  // rho2 e2_ij = rho a_ij) that does not move with chi: the cold and shear stiffness of the solid
  // and its thermal term at T2 = 0, times drho2/dtheta = rho2/(1-theta). The rest,
  // ((gamma2+1) dp2_dT2 T2/(1-theta) + gamma1 p1/theta), scales with the temperatures.
  double dPi0_dtheta_cold = 0.0;
};

Forces forces(const MixtureConstants& k, double rho, double S, const MixtureIsv& isv);

/// The forces after chi moves by dchi at fixed rho, S and theta: T1 and T2 scale by
/// exp(+dchi / (2 c cvg)) and exp(-dchi / (2 (1-c) cvs)) (eq. 6), p1 with T1, p2 linearly in T2.
Forces shift_chi(const MixtureConstants& k, const Forces& f, double rho, double c, double dchi);

/// e(rho, S) of the mixture with its derivatives at fixed extra variables (eq. 7).
Potential mixture_potential(const MixtureConstants& k, double rho, double S, const MixtureIsv& isv);

/// Direct evaluation at (rho, S).
MixturePoint evaluate(const MixtureConstants& k, double rho, double S, const MixtureIsv& isv);

/// Zero-temperature limit of the mixture energy at the phase densities and strain of `ph`: the
/// energy form has a solution only for e above it.
double cold_energy(const MixtureConstants& k, const PhaseSplit& ph, double c);

/// Energy form: (rho, e, ISVs) -> S by safeguarded Newton, then everything else.
MixturePoint energy_form(const MixtureConstants& k, double rho, double e, const MixtureIsv& isv,
                         const SolverOptions& options = {});

/// Temperature form: (rho, T, ISVs) -> S by safeguarded Newton, then everything else.
MixturePoint temperature_form(const MixtureConstants& k, double rho, double T,
                              const MixtureIsv& isv, const SolverOptions& options = {});

}  // namespace ver::eos
