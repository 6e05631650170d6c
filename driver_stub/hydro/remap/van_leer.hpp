// The van Leer limited slope of the remap's linear reconstructions.
#pragma once

namespace ver::hydro {

/// Harmonic-mean slope of the left and right differences a, b (0 at an extremum).
inline double van_leer(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return 2.0 * a * b / (a + b);
}

}  // namespace ver::hydro
