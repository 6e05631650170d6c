#include "driver_stub/hydro2d/output/cell_values2d.hpp"

#include <fmt/format.h>

#include <array>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "driver_stub/hydro/output/profile.hpp"
#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"
#include "driver_stub/hydro2d/output/cell_fields.hpp"
#include "driver_stub/hydro2d/output/format_chunks2d.hpp"

namespace ver::hydro2d {

namespace {

constexpr std::size_t kRowsPerChunk = 512;  // CSV rows (cells) formatted per chunk

int written_extra(const Host2d& h, const std::vector<std::vector<std::string>>& keys, int k) {
  if (k >= static_cast<int>(keys.size())) return 0;
  return std::min(h.state.mats[k].nxv, static_cast<int>(keys[k].size()));
}

}  // namespace

std::vector<std::string> cell_columns2d(const Host2d& h,
                                        const std::vector<std::vector<std::string>>& extra_keys) {
  std::vector<std::string> c;
  for (int k = 0; k < h.nmat(); ++k) c.push_back("vf_" + h.setup.materials[k].name);
  for (const char* name : {"rho", "p", "T", "e", "u_r", "u_z", "q"}) c.emplace_back(name);
  for (int k = 0; k < h.nmat(); ++k) {
    const std::string& m = h.setup.materials[k].name;
    for (const char* name : {"rho_", "p_", "T_", "e_"}) c.push_back(name + m);
    for (int x = 0; x < written_extra(h, extra_keys, k); ++x)
      c.push_back(extra_keys[k][x] + "_" + m);
  }
  // 1 - the materials' fractions: last, so that the columns before it keep their places, and
  // not a vf_ name (no material)
  c.emplace_back("void_fraction");
  return c;
}

void cell_values2d(const Host2d& h, int c, const std::vector<std::vector<std::string>>& extra_keys,
                   std::vector<double>& row) {
  const State2d& s = h.state;
  const RzMesh& m = s.mesh;
  row.clear();
  std::array<double, 4> qr, qz;
  const int i = c % m.nr, j = c / m.nr;
  gather_quad(m.nr, i, j, s.r.data(), s.z.data(), qr, qz);
  const double v = quad_gradient(m.geometry, qr, qz).volume;
  double mass = 0.0, p = 0.0, me = 0.0, mT = 0.0, filled = 0.0;
  for (const auto& f : s.mats) {
    const bool here = f.present(c);
    row.push_back(here ? f.vol[c] / v : 0.0);
    if (!here) continue;
    filled += f.vol[c] / v;
    mass += f.mass[c];
    p += f.vol[c] / v * f.p[c];
    me += f.mass[c] * f.e[c];
    mT += f.mass[c] * f.T[c];
  }
  gather_quad(m.nr, i, j, s.ur.data(), s.uz.data(), qr, qz);
  for (const double value :
       {mass / v, p, mass > 0.0 ? mT / mass : 0.0, mass > 0.0 ? me / mass : 0.0,
        0.25 * (qr[0] + qr[1] + qr[2] + qr[3]), 0.25 * (qz[0] + qz[1] + qz[2] + qz[3]), s.q[c]})
    row.push_back(value);
  for (int k = 0; k < h.nmat(); ++k) {
    const hydro::MaterialField& f = s.mats[k];
    const bool here = f.present(c);
    for (const double value : {f.rho[c], f.p[c], f.T[c], f.e[c]}) row.push_back(here ? value : 0.0);
    for (int x = 0; x < written_extra(h, extra_keys, k); ++x)
      row.push_back(here ? f.xv[static_cast<std::size_t>(c) * f.nxv + x] : 0.0);
  }
  row.push_back(void_fraction(filled));
}

void write_cells_csv2d(const Host2d& h, const std::filesystem::path& file,
                       const std::string& comment,
                       const std::vector<std::vector<std::string>>& extra_keys) {
  using hydro::append_csv_number;
  using hydro::csv_number;
  const State2d& s = h.state;
  const RzMesh& m = s.mesh;
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  out << fmt::format(
      "# t = {} s, cycle {}; {} x {} cells, {}; units: r z cm, rho g/cm3, p q dyn/cm2, T eV, "
      "e erg/g, u cm/s, extra variables in host units (ver_abi.h)\n",
      csv_number(s.t), s.cycle, m.nr, m.nz,
      m.geometry == Geometry::kAxisymmetric ? "axisymmetric (r, z)" : "planar (x, y)");
  out << comment;
  out << "i,j,r,z";
  for (const auto& c : cell_columns2d(h, extra_keys)) out << ',' << c;
  out << '\n';
  fmt::memory_buffer text;
  const std::size_t cells = static_cast<std::size_t>(m.nr) * static_cast<std::size_t>(m.nz);
  format_chunks2d(h, cells, kRowsPerChunk, text,
                  [&](fmt::memory_buffer& part, std::size_t begin, std::size_t end) {
                    std::vector<double> row;
                    std::array<double, 4> qr, qz;
                    for (std::size_t c = begin; c < end; ++c) {
                      const int i = static_cast<int>(c) % m.nr, j = static_cast<int>(c) / m.nr;
                      gather_quad(m.nr, i, j, s.r.data(), s.z.data(), qr, qz);
                      cell_values2d(h, m.cell(i, j), extra_keys, row);
                      fmt::format_to(std::back_inserter(part), "{},{},", i, j);
                      append_csv_number(part, 0.25 * (qr[0] + qr[1] + qr[2] + qr[3]));
                      part.push_back(',');
                      append_csv_number(part, 0.25 * (qz[0] + qz[1] + qz[2] + qz[3]));
                      for (const double v : row) {
                        part.push_back(',');
                        append_csv_number(part, v);
                      }
                      part.push_back('\n');
                    }
                  });
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
}

}  // namespace ver::hydro2d
