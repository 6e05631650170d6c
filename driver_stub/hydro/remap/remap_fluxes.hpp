// The material part of the remap: for every material and face, the fluxes of mass, internal
// energy, stress deviator and extra variables carried by the face's flux volume, with values
// from a van Leer limited linear reconstruction in the donor cell (first order next to an
// interface, a void or a boundary), added into the extensive sums of the receiving cells.
// Mass-weighted quantities (IADVCT 0: specific energy, c, chi, strains, ...) are carried by
// the mass flux, volume-weighted ones (IADVCT 1: theta; the stress deviator) by the volume
// flux; IADVCT 2 (RHOO, ENT) keep their cell's value (a cell new to the material takes the
// donor's).
#pragma once

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Fills the scratch sums acc_* of every material and h.face_mass (total mass flux per face);
/// adds the boundary inflow and outflow of mass and internal energy to the balance.
void material_fluxes(Hydro& h);

/// Writes the sums back into the fields on the fixed grid (removing volume fractions below
/// vf_min, filling round-off gaps), recomputing densities and specific values.
void finish_materials(Hydro& h);

}  // namespace ver::hydro
