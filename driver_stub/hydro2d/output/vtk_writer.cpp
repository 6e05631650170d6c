#include "driver_stub/hydro2d/output/vtk_writer.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "driver_stub/hydro2d/output/format_chunks2d.hpp"

namespace ver::hydro2d {

namespace {

constexpr std::size_t kNumbersPerLine = 6;
constexpr std::size_t kNumbersPerChunk = 256 * kNumbersPerLine;  // whole lines

bool on_fixed_mesh(const State2d& s) {
  const RzMesh& m = s.mesh;
  for (int j = 0; j <= m.nz; ++j)
    for (int i = 0; i <= m.nr; ++i) {
      const int n = m.node(i, j);
      if (s.r[n] != m.r[i] || s.z[n] != m.z[j]) return false;
    }
  return true;
}

/// The numbers of a data array, six to a line, each in the shortest form that reads back to
/// the same double (fmt's "{}"); formatted on the host's threads in chunks of whole lines.
void data_array(const Host2d& h, fmt::memory_buffer& out, const std::string& name, int components,
                const std::vector<double>& values) {
  fmt::format_to(std::back_inserter(out),
                 "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" "
                 "format=\"ascii\">\n",
                 name, components);
  const std::size_t n = values.size();
  format_chunks2d(h, n, kNumbersPerChunk, out,
                  [&](fmt::memory_buffer& part, std::size_t begin, std::size_t end) {
                    for (std::size_t k = begin; k < end; ++k) {
                      fmt::format_to(std::back_inserter(part), FMT_COMPILE("{}"), values[k]);
                      part.push_back((k + 1) % kNumbersPerLine == 0 || k + 1 == n ? '\n' : ' ');
                    }
                  });
  fmt::format_to(std::back_inserter(out), "        </DataArray>\n");
}

void save(const std::filesystem::path& path, const fmt::memory_buffer& out) {
  std::ofstream file(path, std::ios::binary);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  file.close();
  if (!file) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
}

}  // namespace

std::filesystem::path write_vtk(const Host2d& h, const std::vector<CellField>& fields,
                                const std::filesystem::path& stem) {
  const State2d& s = h.state;
  const RzMesh& m = s.mesh;
  const bool rectilinear = on_fixed_mesh(s);
  const char* type = rectilinear ? "RectilinearGrid" : "StructuredGrid";
  std::filesystem::path path = stem;
  path += rectilinear ? ".vtr" : ".vts";
  fmt::memory_buffer out;
  const std::string extent = fmt::format("0 {} 0 {} 0 0", m.nr, m.nz);
  fmt::format_to(std::back_inserter(out),
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"0.1\" "
                 "byte_order=\"LittleEndian\">\n  <{} WholeExtent=\"{}\">\n",
                 type, type, extent);
  fmt::format_to(std::back_inserter(out),
                 "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TIME\" "
                 "NumberOfTuples=\"1\" format=\"ascii\">{:.17g}</DataArray>\n    </FieldData>\n",
                 s.t);
  fmt::format_to(std::back_inserter(out), "    <Piece Extent=\"{}\">\n      <CellData>\n", extent);
  for (const CellField& f : fields) data_array(h, out, f.name, f.components, f.values);
  fmt::format_to(std::back_inserter(out), "      </CellData>\n");
  if (rectilinear) {
    fmt::format_to(std::back_inserter(out), "      <Coordinates>\n");
    data_array(h, out, "r", 1, m.r);
    data_array(h, out, "z", 1, m.z);
    data_array(h, out, "third", 1, {0.0});
    fmt::format_to(std::back_inserter(out), "      </Coordinates>\n");
  } else {
    std::vector<double> points(3 * s.r.size(), 0.0);
    for (std::size_t n = 0; n < s.r.size(); ++n) {
      points[3 * n] = s.r[n];
      points[3 * n + 1] = s.z[n];
    }
    fmt::format_to(std::back_inserter(out), "      <Points>\n");
    data_array(h, out, "points", 3, points);
    fmt::format_to(std::back_inserter(out), "      </Points>\n");
  }
  fmt::format_to(std::back_inserter(out), "    </Piece>\n  </{}>\n</VTKFile>\n", type);
  save(path, out);
  return path;
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                 "byte_order=\"LittleEndian\">\n  <Collection>\n");
  for (const PvdEntry& e : entries)
    fmt::format_to(std::back_inserter(out),
                   "    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                   e.time, e.file);
  fmt::format_to(std::back_inserter(out), "  </Collection>\n</VTKFile>\n");
  save(path, out);
}

}  // namespace ver::hydro2d
