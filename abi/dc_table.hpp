// THE table of DC, the derived constants UINCHK fills (the VER_DC_* constants of the C header
// and of the Fortran module are generated from it by abi/gen/ver_abi_gen.cpp, and
// abi/constants.cpp fills and reads DC by walking it).
//
// DC(1) is the layout tag and DC(2) the checksum; the rows below fill DC(3) on, in order, in
// host units (value in model units times the host factor of its dimension). Each row marked
// in_private is stored a second time, in model units, in the private section that follows the
// public slots (same order), and has a `restore`; the physics calls rebuild the constants from
// that section, which the checksum covers.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "common/units.hpp"
#include "ep_module/derived.hpp"
#include "ep_module/vp_keys.hpp"

namespace ver::abi {

/// What a DC value is computed from (model units).
struct DcSource {
  const VerInput& input;
  const DerivedConstants& dc;
  double cs_init;  // frozen sound speed at the initial state, km/s
};

struct DcRow {
  std::string_view name;     // VER_DC_<name>
  std::string_view meaning;  // the header's comment, with the host unit
  units::Dimension dimension;
  bool in_private;                             // stored again in the private section
  double (*value)(const DcSource&);            // model units
  void (*restore)(DerivedConstants&, double);  // private rows: back from the private copy
};

namespace dc_table {
using units::kDensity, units::kDimensionless, units::kPressure, units::kSpecificEntropy,
    units::kStrainRate, units::kTime, units::kVelocity;
inline constexpr int kFirstRow = 3;  // DC(1) layout tag, DC(2) checksum

inline double fit_form_value(YieldFitForm f) {
  return f == YieldFitForm::kSelfConsistent ? 1.0 : 0.0;
}

// clang-format off
inline constexpr std::array<DcRow, 18> kRows{{
  {"RHO0", "initial density rho0, g/cm3", kDensity, false,
   [](const DcSource& s) { return s.input[Key::RHO]; }, nullptr},
  {"RHO0G", "gas reference density g p0 / c0^2, g/cm3", kDensity, true,
   [](const DcSource& s) { return s.dc.rho0g; }, [](DerivedConstants& d, double x) { d.rho0g = x; }},
  {"RHO0S", "solid reference density, g/cm3", kDensity, false,
   [](const DcSource& s) { return s.input[Key::RHOS]; }, nullptr},
  {"CVG", "gas specific heat c0^2 / (g (g-1) T0), erg/(g eV)", kSpecificEntropy, true,
   [](const DcSource& s) { return s.dc.cvg; }, [](DerivedConstants& d, double x) { d.cvg = x; }},
  {"CVS", "solid specific heat, erg/(g eV)", kSpecificEntropy, false,
   [](const DcSource& s) { return s.input[Key::CVS]; }, nullptr},
  {"C_INIT", "initial gas mass concentration c", kDimensionless, true,
   [](const DcSource& s) { return s.dc.c_init; }, [](DerivedConstants& d, double x) { d.c_init = x; }},
  {"THETA_INIT", "initial gas volume concentration theta", kDimensionless, true,
   [](const DcSource& s) { return s.dc.theta_init; }, [](DerivedConstants& d, double x) { d.theta_init = x; }},
  {"BULK", "solid bulk modulus K = rho0s a0^2, dyn/cm2", kPressure, true,
   [](const DcSource& s) { return s.dc.K; }, [](DerivedConstants& d, double x) { d.K = x; }},
  {"SHEAR", "solid shear modulus G = rho0s b0^2, dyn/cm2", kPressure, true,
   [](const DcSource& s) { return s.dc.G; }, [](DerivedConstants& d, double x) { d.G = x; }},
  {"POISSON", "Poisson's ratio of the solid", kDimensionless, true,
   [](const DcSource& s) { return s.dc.poisson; }, [](DerivedConstants& d, double x) { d.poisson = x; }},
  {"EDOT1", "yield strain rate 10^LGEP1, 1/s", kStrainRate, true,
   [](const DcSource& s) { return s.dc.edot1; }, [](DerivedConstants& d, double x) { d.edot1 = x; }},
  {"EDOT2", "yield strain rate 10^LGEP2, 1/s", kStrainRate, true,
   [](const DcSource& s) { return s.dc.edot2; }, [](DerivedConstants& d, double x) { d.edot2 = x; }},
  {"TAU0_C", "relaxation time tau0 (eq. 15, 17), compression, s", kTime, true,
   [](const DcSource& s) { return s.dc.compression.tau0; }, [](DerivedConstants& d, double x) { d.compression.tau0 = x; }},
  {"D0_C", "D0 (eq. 15, 17), compression, dyn/cm2", kPressure, true,
   [](const DcSource& s) { return s.dc.compression.D0; }, [](DerivedConstants& d, double x) { d.compression.D0 = x; }},
  {"TAU0_T", "tau0, tension, s", kTime, true,
   [](const DcSource& s) { return s.dc.tension.tau0; }, [](DerivedConstants& d, double x) { d.tension.tau0 = x; }},
  {"D0_T", "D0, tension, dyn/cm2", kPressure, true,
   [](const DcSource& s) { return s.dc.tension.D0; }, [](DerivedConstants& d, double x) { d.tension.D0 = x; }},
  {"FIT_FORM", "eq. 17 form used: 0 as printed, 1 self-consistent", kDimensionless, true,
   [](const DcSource& s) { return fit_form_value(s.dc.fit_form); },
   [](DerivedConstants& d, double x) { d.fit_form = x == 1.0 ? YieldFitForm::kSelfConsistent : YieldFitForm::kAsPrinted; }},
  {"CS_INIT", "frozen sound speed at the initial state, cm/s", kVelocity, false,
   [](const DcSource& s) { return s.cs_init; }, nullptr},
}};
// clang-format on

constexpr int private_count() {
  int n = 0;
  for (const DcRow& r : kRows) n += r.in_private ? 1 : 0;
  return n;
}
}  // namespace dc_table

/// 1-based first private slot and the size of DC.
inline constexpr int kDcPrivate = dc_table::kFirstRow + static_cast<int>(dc_table::kRows.size());
inline constexpr int kDcCount = kDcPrivate + dc_table::private_count() - 1;

}  // namespace ver::abi
