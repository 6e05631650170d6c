#include "driver_stub/point/state.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ep_module/vp_keys.hpp"

namespace ver::point {

eos::MixtureIsv mixture_isv(const CeIsv& isv) {
  eos::MixtureIsv m;
  m.e = isv.e;
  m.c = isv.c;
  m.theta = isv.theta;
  m.chi = isv.chi;
  m.lambda = isv.lambda;
  return m;
}

Sym6 stress(const PointState& state) {
  Sym6 sigma = state.s;
  for (int i = 0; i < 3; ++i) sigma[i] -= state.eos.mix.p;
  return sigma;
}

double contract(const Sym6& a, const Sym6& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

std::optional<PointState> initial_state(const Material& m, const ModelLevels& levels,
                                        std::string& error) {
  PointState s;
  s.rho = m.input[Key::RHO];
  s.e = 0.0;
  const eos::MixtureIsv mix = m.initial_isv();
  s.eos = eos::energy_form(m.eos, s.rho, s.e, mix, levels.solver);
  if (s.eos.status != eos::EosStatus::kOk) {
    error = fmt::format("the reference state of {} (rho = {} g/cm3, e = 0) cannot be evaluated: {}",
                        m.name, s.rho, eos::describe(s.eos.status));
    return std::nullopt;
  }
  s.isv.e = mix.e;
  s.isv.c = mix.c;
  s.isv.theta = mix.theta;
  s.isv.chi = mix.chi;
  s.isv.lambda = mix.lambda;
  s.isv.rho_old = s.rho;
  s.isv.S_old = s.eos.S;
  s.modulus = s.rho * s.eos.mix.cs2;
  return s;
}

}  // namespace ver::point
