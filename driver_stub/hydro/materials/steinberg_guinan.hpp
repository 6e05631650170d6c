// Steinberg-Guinan strength (Steinberg, UCRL-MA-106439 change 1, 1996) for the host's copper:
// hypoelastic deviator with radial return to the yield surface, on blocks of cells.
//   G = G0 [1 + A p eta^(-1/3) - B (T - 300 K)],
//   Y = min(Y0 [1 + beta (eps_p + eps_i)]^n, Ymax) [1 + A p eta^(-1/3) - B (T - 300 K)],
//   G = Y = 0 at and above the melt temperature (a constant here).
#pragma once

namespace ver::hydro {

/// Steinberg-Guinan strength (Steinberg 1996), host units.
struct SteinbergGuinanParams {
  double g0 = 4.77e11;  // dyn/cm2 (47.7 GPa)
  double y0 = 1.2e9;    // dyn/cm2 (0.12 GPa)
  double ymax = 6.4e9;  // dyn/cm2 (0.64 GPa)
  double beta = 36.0;
  double n = 0.45;
  double a = 2.83e-12;                   // 1/(dyn/cm2) (2.83 1/Mbar)
  double b = 3.77e-4 * 11604.51812;      // 1/eV (3.77e-4 1/K)
  double eps_i = 0.0;                    // initial plastic strain
  double t_melt = 1790.0 / 11604.51812;  // eV
  double t_ref = 300.0 / 11604.51812;    // eV, the reference of the temperature term
};

class SteinbergGuinan {
 public:
  SteinbergGuinan() = default;
  SteinbergGuinan(const SteinbergGuinanParams& params, double rho0) : k_(params), rho0_(rho0) {}

  /// Advances the deviators s(6, n) (11, 22, 33, 12, 23, 31; dyn/cm2, tension positive) and the
  /// equivalent plastic strains eps(ld, n) (row 0 of the material's extra variables, leading
  /// dimension ld) over dt with the half-step strain rates d(6, n), at the pressure p and
  /// temperature T of the start of the step and the density rho at n+1. shear(n) gets G.
  void update_block(int n, double dt, const double* rho, const double* p, const double* T,
                    const double* d, double* s, double* eps, int ld, double* shear) const;

  /// The shear modulus G(rho, p, T) of n cells (0 at and above the melt temperature).
  void shear_block(int n, const double* rho, const double* p, const double* T, double* shear) const;

 private:
  double factor(double rho, double p, double T) const;
  SteinbergGuinanParams k_;
  double rho0_ = 1.0;
};

}  // namespace ver::hydro
