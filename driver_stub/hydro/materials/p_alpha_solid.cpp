#include "driver_stub/hydro/materials/p_alpha_solid.hpp"

#include "driver_stub/hydro/cycle/units.hpp"
#include "eos_module/constants.hpp"
#include "eos_module/phases.hpp"
#include "eos_module/potential.hpp"

namespace ver::hydro {

namespace {

constexpr double kErgPerGPerKmPerS2 = 1e10;  // (km/s)^2 in erg/g

eos::SolidConstants library(const SolidHostConstants& c) {
  return eos::SolidConstants{c.rho0, c.a0, c.b0, c.alpha, c.beta, c.gamma, c.cv, c.T0, c.p0};
}

}  // namespace

PAlphaSolid::PAlphaSolid(const SolidRow& row) {
  k_.rho0 = row.rhos;
  k_.a0 = row.c0s * kCmPerSPerKmPerS;
  k_.b0 = row.b0s * kCmPerSPerKmPerS;
  k_.alpha = row.alf;
  k_.beta = row.bet;
  k_.gamma = row.gams;
  k_.cv = row.cvs * kErgPerGPerKmPerS2 * kKelvinPerEv;  // (km/s)^2/K -> erg/(g eV)
  k_.T0 = kRoomTemperature;                             // 293 K, as the library's T0
  k_.p0 = row.prs0 * kDynPerGPa;
  shear0_ = k_.rho0 * k_.b0 * k_.b0;  // eq. 13 at delta = 1
}

SolidPoint PAlphaSolid::at(double rho_s, double e) const {
  // the reference isentrope S = 0 of eq. 11 (no strain energy)
  const eos::Potential f = eos::solid_potential(library(k_), rho_s, 0.0, 0.0);
  const eos::Thermo r = eos::thermo_from(f, rho_s);
  const double th = e - f.e;  // thermal energy above the isentrope
  SolidPoint s;
  s.dpde = k_.gamma * rho_s;
  s.p = r.p + s.dpde * th;
  // d/drho [p_r + gamma rho (e - e_r)] at fixed e, with de_r/drho = p_r / rho^2
  s.dpdr = r.cs2 + k_.gamma * th - k_.gamma * r.p / rho_s;
  s.cs2 = s.dpdr + s.p / (rho_s * rho_s) * s.dpde;
  s.T = r.T + th / k_.cv;
  return s;
}

double PAlphaSolid::energy_at(double rho_s, double T) const {
  const eos::Potential f = eos::solid_potential(library(k_), rho_s, 0.0, 0.0);
  return f.e + k_.cv * (T - f.e_S);
}

}  // namespace ver::hydro
