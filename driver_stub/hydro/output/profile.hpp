// The per-cell output values (profiles CSV and tracer histories): cell centre, material volume
// fractions, mixture rho, p, T, u, sigma_xx, q, e, then per material its rho, p, T, e, s_xx,
// extra variables (VER: the 15 CE values by their plot keys, TET = theta, XI = chi) and output
// columns (VER: the phase temperatures T1, T2 from EOSVET). Host units.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro/cycle/hydro.hpp"

namespace ver::hydro {

/// Column names of cell_values (without x), "name[unit]" free: units go in the header comment.
std::vector<std::string> value_columns(const Hydro& h);

/// The materials' output columns (HostMaterial::output_columns; VER: T1, T2) on a list of
/// cells: values[k][c * n + i] is material k's column c at the list's cell i (0 where absent).
struct OutputValues {
  std::size_t n = 0;
  std::vector<std::vector<double>> values;
};

/// Computes them with one block call per material on its cells of the list (gathered). Throws
/// CycleError naming the material and the cell when a call fails.
OutputValues output_values(const Hydro& h, const std::vector<int>& cells);

/// The values of cell j (order of value_columns); u_now are the node velocities at t, `out` the
/// output columns of a list of cells whose entry `at` is cell j.
void cell_values(const Hydro& h, int j, const std::vector<double>& u_now, const OutputValues& out,
                 std::size_t at, std::vector<double>& row);

/// Writes the profile of the current state: a comment line with t, cycle and units, the
/// '#' lines of `comment` (provenance), the header, one row per cell (x = cell centre).
/// Throws std::runtime_error on I/O failure.
void write_profile(const Hydro& h, const std::filesystem::path& file,
                   const std::string& comment = {});

/// A number in the shortest form that reads back to the same double ("nan" for a non-finite
/// one, "0" for either zero).
std::string csv_number(double v);

/// csv_number(v) appended to `out` (no allocation).
void append_csv_number(fmt::memory_buffer& out, double v);

}  // namespace ver::hydro
