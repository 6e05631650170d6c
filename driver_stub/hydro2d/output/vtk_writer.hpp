// VTK XML output of the 2D host (docs/host2d.md section 5), ASCII, every number in the shortest
// form that reads back to the same double (formatted on the host's threads, format_chunks2d.hpp):
// a rectilinear grid (.vtr) while the nodes are on the fixed mesh (Eulerian mode), a structured
// grid (.vts, the moved node positions as points) once they have moved (Lagrangian mode); the
// cell data of cell_fields.hpp and the time as the field TIME. A .pvd collection lists the
// files of a run with their times (ParaView and VisIt read it as a time series).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro2d/output/cell_fields.hpp"

namespace ver::hydro2d {

/// Writes `stem`.vtr or `stem`.vts and returns the path written. Throws std::runtime_error
/// naming the file when it cannot be written.
std::filesystem::path write_vtk(const Host2d& h, const std::vector<CellField>& fields,
                                const std::filesystem::path& stem);

struct PvdEntry {
  double time = 0.0;
  std::string file;  // relative to the .pvd file's folder
};

/// Writes the collection `path` (.pvd). Throws std::runtime_error naming the file.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

}  // namespace ver::hydro2d
