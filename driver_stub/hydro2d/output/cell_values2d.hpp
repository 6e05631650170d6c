// The per-cell values of the 2D host's CSV outputs, the tracer histories and the cells CSV of
// an edit (docs/host2d.md section 5), with the 1D host's profile conventions: the volume
// fraction of every material, the mixture's values, then every material's own values and its
// extra variables by their keys. Host units (cm, g, s, eV, erg, dyn).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro2d/cycle/host2d.hpp"

namespace ver::hydro2d {

/// The names of cell_values2d's values: vf_<m> per material, the mixture's rho, p
/// (volume-weighted), T, e (mass-weighted), u_r, u_z (the mean of the four nodes'), q, then per
/// material rho_, p_, T_, e_<m> and its extra variables by the keys of extra_keys[m]
/// (<key>_<m>; a material without keys writes none), last `void_fraction` (1 - the
/// materials' fractions, at least 0).
std::vector<std::string> cell_columns2d(
    const Host2d& h, const std::vector<std::vector<std::string>>& extra_keys = {});

/// The values of cell c, in the order of cell_columns2d (`row` cleared first; 0 for a material
/// absent from the cell; the volume is that of the current, possibly moved, quadrilateral).
void cell_values2d(const Host2d& h, int c, const std::vector<std::vector<std::string>>& extra_keys,
                   std::vector<double>& row);

/// cells_NNNN.csv of an edit: the line "# t = ... s, cycle N; units ...", the '#' lines of
/// `comment` (provenance), the header "i,j,r,z,<cell_columns2d>" (r, z: the mean of the cell's
/// four nodes), one row per cell in cell order (c = j nr + i), numbers that read back to the same
/// doubles. Throws std::runtime_error naming the file that cannot be written.
void write_cells_csv2d(const Host2d& h, const std::filesystem::path& file,
                       const std::string& comment = {},
                       const std::vector<std::vector<std::string>>& extra_keys = {});

}  // namespace ver::hydro2d
