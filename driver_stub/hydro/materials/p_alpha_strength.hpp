// Von Mises strength of a P-alpha material: hypoelastic trial deviator s + 2 G D' dt and radial
// return to sqrt(3/2 s:s) <= Y, with the solid's shear modulus and yield scaled by the solid
// volume fraction 1/alpha (the Carroll-Holt scaling of the stress, as for the pressure; Jutzi
// et al. 2008, as in Spheral's PorousStrengthModel):  G = G0 / alpha,  Y = Y0 / alpha.
#pragma once

namespace ver::hydro {

/// matep N VM <name> [G0= Y0=]: von Mises strength of a P-alpha material, the solid's shear
/// modulus and yield (0: from the row, rho0s b0^2 and Y1C), scaled by 1/alpha in the cell.
struct VonMisesParams {
  double g0 = 0.0;   // dyn/cm2
  double y0 = -1.0;  // dyn/cm2 (< 0: the row's Y1C)
};

class PAlphaStrength {
 public:
  PAlphaStrength() = default;
  PAlphaStrength(double g0, double y0) : g0_(g0), y0_(y0) {}

  /// Advances the deviators s(6, n) over dt with the half-step strain rates d(6, n); phi the
  /// solid volume fractions 1/alpha (leading dimension ld) at the start of the step; shear(n)
  /// gets G.
  void update_block(int n, double dt, const double* phi, int ld, const double* d, double* s,
                    double* shear) const;
  /// G of n cells.
  void shear_block(int n, const double* phi, int ld, double* shear) const;
  double g0() const { return g0_; }
  double y0() const { return y0_; }

 private:
  double g0_ = 0.0, y0_ = 0.0;
};

}  // namespace ver::hydro
