#include "driver_stub/hydro2d/output/cell_fields.hpp"

#include <array>

#include "driver_stub/hydro2d/mesh/volume_gradient.hpp"

namespace ver::hydro2d {

std::vector<CellField> cell_fields(const Host2d& h,
                                   const std::vector<std::vector<std::string>>& extra_keys,
                                   bool deviators) {
  const State2d& s = h.state;
  const RzMesh& m = s.mesh;
  const auto nc = static_cast<std::size_t>(m.cells());
  std::vector<CellField> out;
  // the reference add() returns is valid until the next add()
  auto add = [&](std::string name, int components) -> std::vector<double>& {
    out.push_back(CellField{std::move(name), components, std::vector<double>(components * nc)});
    return out.back().values;
  };
  std::vector<double> volume(nc);
  std::array<double, 4> qr, qz;
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      gather_quad(m.nr, i, j, s.r.data(), s.z.data(), qr, qz);
      volume[m.cell(i, j)] = quad_gradient(m.geometry, qr, qz).volume;
    }
  for (int k = 0; k < h.nmat(); ++k) {
    auto& vf = add("vf_" + h.setup.materials[k].name, 1);
    for (std::size_t c = 0; c < nc; ++c) vf[c] = s.mats[k].vol[c] / volume[c];
  }
  auto& empty = add("void_fraction", 1);  // 1 - the materials' fractions
  for (std::size_t c = 0; c < nc; ++c) {
    double filled = 0.0;
    for (const auto& f : s.mats) filled += f.vol[c] / volume[c];
    empty[c] = void_fraction(filled);
  }
  // the four fields first, then the references: a later push_back would move the earlier ones
  const std::size_t first = out.size();
  for (const char* name : {"rho", "p", "T", "e"}) add(name, 1);
  auto& rho = out[first].values;
  auto& p = out[first + 1].values;
  auto& T = out[first + 2].values;
  auto& e = out[first + 3].values;
  for (std::size_t c = 0; c < nc; ++c) {
    double mass = 0.0;
    for (const auto& f : s.mats) {
      mass += f.mass[c];
      p[c] += f.vol[c] / volume[c] * f.p[c];
      T[c] += f.mass[c] * f.T[c];
      e[c] += f.mass[c] * f.e[c];
    }
    rho[c] = mass / volume[c];
    T[c] = mass > 0.0 ? T[c] / mass : 0.0;
    e[c] = mass > 0.0 ? e[c] / mass : 0.0;
  }
  auto& u = add("velocity", 3);
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const std::size_t c = static_cast<std::size_t>(m.cell(i, j));
      gather_quad(m.nr, i, j, s.ur.data(), s.uz.data(), qr, qz);
      u[3 * c] = 0.25 * (qr[0] + qr[1] + qr[2] + qr[3]);
      u[3 * c + 1] = 0.25 * (qz[0] + qz[1] + qz[2] + qz[3]);
    }
  add("q", 1) = s.q;
  for (int k = 0; k < h.nmat(); ++k) {
    const hydro::MaterialField& f = s.mats[k];
    const std::string& name = h.setup.materials[k].name;
    add("rho_" + name, 1) = f.rho;
    add("p_" + name, 1) = f.p;
    add("T_" + name, 1) = f.T;
    add("e_" + name, 1) = f.e;
    if (deviators) {
      auto& dev = add("s_" + name, 4);  // the stress deviator: rr, zz, tt, rz
      for (std::size_t c = 0; c < nc; ++c)
        for (std::size_t a = 0; a < 4; ++a) dev[4 * c + a] = f.s[6 * c + a];
    }
    if (k >= static_cast<int>(extra_keys.size())) continue;
    for (int x = 0; x < f.nxv && x < static_cast<int>(extra_keys[k].size()); ++x) {
      auto& v = add(extra_keys[k][x] + "_" + name, 1);
      for (std::size_t c = 0; c < nc; ++c) v[c] = f.xv[c * f.nxv + x];
    }
  }
  return out;
}

}  // namespace ver::hydro2d
