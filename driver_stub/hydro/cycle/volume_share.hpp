// The mixed-cell rule of the Lagrangian step (docs/host.md, "Mixed cells"): how the volume
// change of a cell is shared among its materials and its void.
//  - compression: the void closes first; the rest is shared among the materials;
//  - expansion of a cell with void: the materials expand towards zero pressure (at most
//    V_m p_m / K_m each, linearised), the void takes the rest; a cell without void gives the
//    whole expansion to its materials;
//  - among materials the share is proportional to V_m / K_m (K_m = rho c^2 of the material),
//    so that every material's pressure changes by the same amount to first order.
#pragma once

namespace ver::hydro {

/// vm[k]: material volumes at n (0: absent) -> at n+1; p[k] pressures and K[k] moduli at n;
/// v_old, v_new the cell volumes. A single material without void gets v_new exactly.
void share_volume(int nm, double v_old, double v_new, double* vm, const double* p, const double* K);

}  // namespace ver::hydro
