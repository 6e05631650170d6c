// The end of the energy update of a P-alpha material in the Lagrangian step (energy.cpp):
// the commit of alpha(n+1). The energy itself is updated as for every host material: the
// time-centred work with the predictor's pressure at (rho(n+1), e*) and the linearisation
// p = p* + (dp/de)_rho (e - e*), where the predictor solves the alpha-p coupling from
// (alpha(n), p(n)) and (dp/de)_rho is taken along the branch the cell is on (PAlphaCell::dpde).
// A Newton iteration of the centred equation in e was tried: it did not improve the energy
// balance of a symmetric impact (1.5e-5 / -3.8e-5 linearised, 2.5e-5 / 6.8e-5 iterated, at 1 /
// 4 km/s, 200 cells) and cost twelve times as much, so the linearisation stays.
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Stores alpha(n+1) along its path from (alpha(n), p(n)) at the fields' new (rho, e) (call
/// after the fields took them; f.p is still p(n), the end-of-cycle EOS recomputes it).
CycleFailure p_alpha_commit(Hydro& h, int k);

}  // namespace ver::hydro
