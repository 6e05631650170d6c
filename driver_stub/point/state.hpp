// The state of the homogeneous material point between steps, in model units (cm, g, 10 us, K;
// GPa, (km/s)^2).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "eos_module/mixture.hpp"
#include "ep_module/material.hpp"
#include "ep_module/model_levels.hpp"
#include "ep_module/update.hpp"

namespace ver::point {

struct PointState {
  double t = 0.0;         // 10 us
  double rho = 0.0;       // g/cm3
  double e = 0.0;         // specific internal energy, (km/s)^2
  CeIsv isv;              // the 15 CE variables; RHOO = rho and ENT = S (post-EOS store done)
  Sym6 s{};               // mixture stress deviator, GPa
  eos::MixturePoint eos;  // energy form at (rho, e, isv): p, T, phase states, S
  Sym6 D{};               // velocity gradient of the step that led here, 1/(10 us)
  std::array<double, 3> strain{};  // log strains int D_ii dt from the path's start
  double entropy_produced = 0.0;   // sum of the kernel's entropy production, (km/s)^2/K
  double modulus = 0.0;            // uniaxial-strain modulus, GPa (stiffness for the solves)
};

/// The 13 EOS extra variables of the CE group (the report's VERSWP copy).
eos::MixtureIsv mixture_isv(const CeIsv& isv);

/// Full stress s - p I, GPa, order 11, 22, 33, 12, 23, 31.
Sym6 stress(const PointState& state);

/// a : b for symmetric tensors in the 6-component order (off-diagonal terms count twice).
double contract(const Sym6& a, const Sym6& b);

/// The reference state of the material (rho0, e = 0, initial c and theta, S from the EOS);
/// nullopt and `error` set when the EOS cannot evaluate it.
std::optional<PointState> initial_state(const Material& m, const ModelLevels& levels,
                                        std::string& error);

}  // namespace ver::point
