// Mie-Grueneisen EOS with a linear Us-up Hugoniot reference and Gamma rho = const (the host's
// copper), energy form on blocks. Temperature from the isentrope through (rho0, T0) and a
// constant cv: e(rho, T) = e_s(rho) + cv (T - T_s(rho)), T_s = T0 exp(Gamma0 (1 - rho0/rho)).
#pragma once

#include <vector>

namespace ver::hydro {

/// mat<N> mgrun <name> [R0= CS= S1= G0= CV= T0=]
struct MieGruneisenParams {
  double rho0 = 8.93;                // g/cm3
  double c0 = 3.94e5;                // cm/s
  double s = 1.49;                   // Us-up slope
  double gamma0 = 2.02;              // Grueneisen (Gamma rho = const)
  double cv = 3.83e6 * 11604.51812;  // erg/(g eV) (383 J/(kg K))
  double t0 = 293.0 / 11604.51812;   // eV, reference temperature (e = 0 at rho0, T0)
};

class MieGruneisen {
 public:
  MieGruneisen() = default;
  explicit MieGruneisen(const MieGruneisenParams& params);

  /// p (dyn/cm2), T (eV), cs (cm/s), dpde = (dp/de)_rho for n cells; returns the index of the
  /// first cell outside the EOS's range (compression beyond 0.9 of the Hugoniot's limit,
  /// rho <= 0, non-finite input), or -1.
  int energy_block(int n, const double* rho, const double* e, double* p, double* T, double* cs,
                   double* dpde) const;

  /// Specific energy at (rho, T).
  double energy_at(double rho, double T) const;
  const MieGruneisenParams& params() const { return k_; }

 private:
  double isentrope_energy(double eta) const;

  MieGruneisenParams k_;
  double eta_lo_ = 0.3, eta_hi_ = 3.0, h_ = 5e-4;
  std::vector<double> es_;  // e_s on a uniform grid of eta
};

}  // namespace ver::hydro
