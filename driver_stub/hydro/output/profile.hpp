// The per-cell output values (profiles CSV and tracer histories): cell centre, material volume
// fractions, mixture rho, p, T, u, sigma_xx, q, e, then per material its rho, p, T, e, s_xx and
// extra variables (VER: the 15 CE values by their plot keys, TET = theta, XI = chi). Host units.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Column names of cell_values (without x), "name[unit]" free: units go in the header comment.
std::vector<std::string> value_columns(const Hydro& h);

/// The values of cell j (order of value_columns); u_now are the node velocities at t.
void cell_values(const Hydro& h, int j, const std::vector<double>& u_now, std::vector<double>& row);

/// Writes the profile of the current state: a comment line with t, cycle and units, the
/// '#' lines of `comment` (provenance), the header, one row per cell (x = cell centre).
/// Throws std::runtime_error on I/O failure.
void write_profile(const Hydro& h, const std::filesystem::path& file,
                   const std::string& comment = {});

/// A number in the shortest form that reads back to the same double.
std::string csv_number(double v);

}  // namespace ver::hydro
