// The thermodynamic frame of one cell's kinetic step (docs/model.md section 3): rho at n+1, S at n
// and the solid's elastic specific strain a = e_ij - theta lambda_ij (rho2 e2_ij = rho a_ij)
// predicted at n+1; theta and chi are the unknowns. Everything a trial evaluation reads, and
// nothing it writes: every trial is a pure function of the frame and its arguments.
#pragma once

#include "eos_module/deviator.hpp"
#include "eos_module/mixture.hpp"
#include "ep_module/model_levels.hpp"
#include "ep_module/update.hpp"

namespace ver {

struct Frame {
  const UpdateConstants& k;
  const ModelLevels& levels;
  double rho, S, dt, theta_old, chi_old;
  eos::Deviator5 a;
  double c;
};

/// The frame of a cell's kinetic step with the solid's strain of n (steps 0-2 of update_cell).
Frame kinetics_frame(const UpdateConstants& k, const ModelLevels& levels, const CellInput& in,
                     const CeIsv& isv);

/// Step 0 of update_cell (strength on): the frame's strain predicted at n+1 by the elastic trial
/// a* = a_n + dt D'/rho_{n+1/2} (`a_trial`; strength off: a* = a_n and the frame keeps a_n) and
/// its stress return. False when the return does not converge (`iterations`: its Newton steps).
bool predict_strain(Frame& f, const CellInput& in, const CeIsv& isv, eos::Deviator5& a_trial,
                    int& iterations);

/// Extra variables at trial (theta, chi) under the convention e1_ij = 0 (docs/model.md section 2):
/// lambda = -a, e = (1 - theta) a.
inline eos::MixtureIsv trial_isv(const Frame& f, double theta, double chi) {
  eos::MixtureIsv isv;
  isv.c = f.c;
  isv.theta = theta;
  isv.chi = chi;
  for (int i = 0; i < 5; ++i) {
    isv.lambda[i] = -f.a[i];
    isv.e[i] = (1.0 - theta) * f.a[i];
  }
  return isv;
}

/// kappa = dr/dchi at fixed rho, S and theta, r = ln(T1/T2) (heat_exchange.hpp).
inline double ratio_slope(const Frame& f) {
  return 0.5 / (f.c * f.k.eos.gas.cv) + 0.5 / ((1.0 - f.c) * f.k.eos.solid.cv);
}

}  // namespace ver
