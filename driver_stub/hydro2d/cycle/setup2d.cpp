#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "driver_stub/hydro/materials/ideal_gas.hpp"
#include "driver_stub/hydro2d/cycle/balance2d.hpp"
#include "driver_stub/hydro2d/cycle/boundary2d.hpp"
#include "driver_stub/hydro2d/cycle/fill2d.hpp"
#include "driver_stub/hydro2d/cycle/host2d.hpp"
#include "driver_stub/hydro2d/cycle/material_calls2d.hpp"
#include "driver_stub/hydro2d/cycle/rows2d.hpp"
#include "driver_stub/hydro2d/cycle/runs2d.hpp"
#include "driver_stub/hydro2d/cycle/thermo2d.hpp"

namespace ver::hydro2d {

namespace {

void check_setup(const Setup2d& s) {
  const bool axis_low = s.sides[static_cast<int>(Side::kRLow)] == Boundary2d::kAxis;
  if (axis_low != (s.geometry == Geometry::kAxisymmetric && s.r0 == 0.0))
    throw std::invalid_argument(fmt::format(
        "boundary: the r-low side is the axis exactly when the mesh is axisymmetric with r0 = 0 "
        "(r0 = {} cm)",
        s.r0));
  for (int k = 1; k < 4; ++k)
    if (s.sides[k] == Boundary2d::kAxis)
      throw std::invalid_argument("boundary: only the r-low side can be the axis");
  if (s.materials.empty() || static_cast<int>(s.materials.size()) > hydro::kMaxMaterials)
    throw std::invalid_argument(
        fmt::format("materials: {} (1 .. {})", s.materials.size(), hydro::kMaxMaterials));
  for (std::size_t g = 0; g < s.regions.size(); ++g) {
    const Region2d& r = s.regions[g];
    if (r.material < 0 || r.material >= static_cast<int>(s.materials.size()))
      throw std::invalid_argument(
          fmt::format("region {}: material {} does not exist", g + 1, r.material));
    if (!(r.rho > 0.0) || !std::isfinite(r.rho))
      throw std::invalid_argument(fmt::format("region {}: density {} g/cm3", g + 1, r.rho));
  }
}

void resize_work(Host2d& h) {
  const auto nc = static_cast<std::size_t>(h.state.mesh.cells());
  const auto nn = static_cast<std::size_t>(h.state.mesh.nodes());
  Work2d& w = h.work;
  for (auto* a : {&w.r0, &w.z0, &w.ur0, &w.uz0, &w.node_mass, &w.fr, &w.fz, &w.ext_r, &w.ext_z,
                  &w.imp_r, &w.imp_z})
    a->assign(nn, 0.0);
  for (auto* a : {&w.v0, &w.v_half, &w.v1, &w.p_cell, &w.rho_cell, &w.c_cell}) a->assign(nc, 0.0);
  w.fp.assign(8 * nc, 0.0);
  w.fq.assign(8 * nc, 0.0);
  w.fs.assign(8 * nc, 0.0);
  w.s_cell.assign(4 * nc, 0.0);
  w.shape.assign(nc, ShapeIntegrals{});
  w.p_ext.assign(2 * static_cast<std::size_t>(h.state.mesh.nr + h.state.mesh.nz), 0.0);
  w.chunk_failures.assign(static_cast<std::size_t>(row_chunks(h.state.mesh.nz + 1)), Failure2d{});
  w.chunk_removed.assign(w.chunk_failures.size(), 0.0);
  w.chunk_calls.assign(w.chunk_failures.size(), ChunkCalls2d{});
  w.chunk_flags.assign(w.chunk_failures.size(), 0);
  w.mats.resize(h.setup.materials.size());
  for (MaterialWork2d& m : w.mats) {
    for (auto* a : {&m.vol0, &m.vol_half, &m.rho_half, &m.e_half, &m.p_half, &m.T_half, &m.cs_half,
                    &m.dpde, &m.p_new, &m.T_new, &m.cs_new, &m.rho_new, &m.shear, &m.dpdr, &m.dpdt,
                    &m.dedr, &m.dedt, &m.S})
      a->assign(nc, 0.0);
    m.d.assign(6 * nc, 0.0);
    m.ist.assign(nc, 0);
    m.nit.assign(3 * nc, 0);
    m.runs.reserve(nc);
  }
}

/// The 1D host's materials of the set-up: a Material2d's model, or the ideal gas of its gamma
/// and cv.
std::vector<hydro::Material> build_materials2d(const Setup2d& setup) {
  std::vector<hydro::Material> out;
  for (std::size_t k = 0; k < setup.materials.size(); ++k) {
    const Material2d& entry = setup.materials[k];
    hydro::Material m;
    m.id = static_cast<int>(k) + 1;
    m.name = entry.name;
    if (entry.model) {
      m.model = entry.model;
    } else {
      hydro::IdealGasParams gas;
      gas.gamma = entry.gamma;
      gas.cv = entry.cv;
      m.model = hydro::make_ideal_gas_material(gas);
    }
    m.model->set_name(m.name);
    m.vars = m.model->variables();
    out.push_back(std::move(m));
  }
  return out;
}

/// The region's state as the 1D host's deck gives it to a material.
hydro::StateSpec state_of(const Region2d& g) {
  hydro::StateSpec st;
  st.material = g.material;
  st.density = g.rho;
  if (g.e >= 0.0) {
    st.energy = g.e;
  } else if (g.T >= 0.0) {
    st.temperature = g.T;
  } else {
    st.pressure = g.p;
  }
  return st;
}

void check_densities(const Host2d& h) {
  for (std::size_t g = 0; g < h.setup.regions.size(); ++g) {
    const Region2d& r = h.setup.regions[g];
    hydro::Insert ins;
    ins.name = fmt::format("region {}", g + 1);
    ins.state = state_of(r);
    if (const std::string problem = h.materials[r.material].model->density_problem(ins);
        !problem.empty())
      throw std::invalid_argument(fmt::format("region {}: {}", g + 1, problem));
  }
}

/// Every cell's materials from the regions (cycle/fill2d.hpp: a filled cell is the last region
/// holding its centre, a cell reaching into the void gets each region's share and the rest is
/// void; Lagrangian mode refuses void): volume, density, mass, the extra variables' initial
/// values and the material's initial value (the energy, or the temperature for the kinds that
/// start from one, into `temperature`). Two regions of one material in a cell: the material
/// takes their volumes and the state of the region with the larger share.
void fill_cells(Host2d& h, std::vector<std::vector<double>>& temperature) {
  State2d& s = h.state;
  const RzMesh& m = s.mesh;
  const std::vector<Region2d>& regions = h.setup.regions;
  std::vector<double> share, best(h.materials.size());
  std::vector<const Region2d*> state(h.materials.size());
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const double void_fraction =
          cell_fill(m.geometry, regions, m.r[i], m.r[i + 1], m.z[j], m.z[j + 1], share);
      if (void_fraction > 0.0 && !h.setup.control.eulerian)
        throw std::invalid_argument(fmt::format(
            "regions: cell ({}, {}) at r = {} cm, z = {} cm is {:.3g} void: in Lagrangian mode "
            "the regions must fill the mesh",
            i, j, 0.5 * (m.r[i] + m.r[i + 1]), 0.5 * (m.z[j] + m.z[j + 1]), void_fraction));
      const int c = m.cell(i, j);
      std::fill(best.begin(), best.end(), 0.0);
      std::fill(state.begin(), state.end(), nullptr);
      for (std::size_t g = 0; g < regions.size(); ++g) {
        if (!(share[g] > 0.0)) continue;
        const int k = regions[g].material;
        s.mats[k].vol[c] += share[g] * m.cell_volume(i, j);
        if (share[g] > best[k]) {
          best[k] = share[g];
          state[k] = &regions[g];
        }
      }
      for (int k = 0; k < h.nmat(); ++k) {
        if (state[k] == nullptr) continue;
        const Region2d& owner = *state[k];
        const hydro::Material& mat = h.materials[k];
        hydro::MaterialField& f = s.mats[k];
        f.rho[c] = owner.rho;
        f.mass[c] = owner.rho * f.vol[c];
        const double value = mat.model->initial_value(state_of(owner));
        if (mat.model->starts_from_temperature()) {
          temperature[k][c] = value;
        } else {
          f.e[c] = value;
        }
        for (int r = 0; r < mat.nxv(); ++r)
          f.xv[static_cast<std::size_t>(mat.nxv()) * c + r] = mat.vars[r].init;
      }
    }
}

/// Every material's cells' places on its spans before the first EOS pass (the 1D host's
/// place_materials): the cell centroids (r, z) of the fixed mesh (the rectangles' area
/// centroids, their mid-points) and the cell size min(dr, dz) (a programmed burn's lighting
/// times; docs/buried_charge.md).
void place_materials2d(Host2d& h) {
  const RzMesh& m = h.state.mesh;
  const auto nc = static_cast<std::size_t>(m.cells());
  std::vector<double> rc(nc), zc(nc), size(nc);
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i) {
      const auto c = static_cast<std::size_t>(m.cell(i, j));
      const double r0 = m.r[i], r1 = m.r[i + 1];
      rc[c] = 0.5 * (r0 + r1);
      zc[c] = 0.5 * (m.z[j] + m.z[j + 1]);
      size[c] = std::min(r1 - r0, m.z[j + 1] - m.z[j]);
    }
  for (int k = 0; k < h.nmat(); ++k) {
    const hydro::HostMaterial& mat = *h.materials[k].model;
    find_row_runs(h.state.mats[k].vol, m.nr, h.work.mats[k].runs);
    const Failure2d f =
        each_run(h, k, [&](const hydro::MaterialSpan& b, hydro::BlockCalls& c, int a) {
          const auto at = static_cast<std::size_t>(a);
          const hydro::CellPlaces where{rc.data() + at, zc.data() + at, size.data() + at};
          return mat.place(b, where, c);
        });
    if (f.failed)
      throw std::invalid_argument(fmt::format("set-up: {}: {}", h.materials[k].name, f.reason));
  }
}

/// The initial thermodynamic state as the 1D host's make_hydro: the materials' own start from
/// their temperatures (VER: the energy from EOSVES, usm from VERDRV with dt = 0), the EOS, the
/// initial strength (Steinberg-Guinan's shear modulus at (p, T)), the EOS again for usm.
void initial_thermo(Host2d& h, const std::vector<std::vector<double>>& temperature) {
  const int nr = h.state.mesh.nr;
  for (int k = 0; k < h.nmat(); ++k) {
    const hydro::HostMaterial& m = *h.materials[k].model;
    if (!m.starts_from_temperature()) continue;
    find_row_runs(h.state.mats[k].vol, nr, h.work.mats[k].runs);
    const Failure2d f =
        each_run(h, k, [&](const hydro::MaterialSpan& b, hydro::BlockCalls& c, int a) {
          return m.start(b, temperature[k].data() + a, c);
        });
    if (f.failed)
      throw std::invalid_argument(
          fmt::format("initial state: {}: {}", h.materials[k].name, f.reason));
  }
  for (int pass = 0; pass < 2; ++pass) {
    if (Failure2d f = finish_thermo2d(h, false); f.failed)
      throw std::invalid_argument(fmt::format(
          "initial state: cell {}{}{}: {}", f.cell, f.material >= 0 ? ", material " : "",
          f.material >= 0 ? h.materials[f.material].name : "", f.reason));
    for (int k = 0; k < h.nmat() && pass == 0; ++k) {
      const hydro::HostMaterial& m = *h.materials[k].model;
      each_run(h, k, [&](const hydro::MaterialSpan& b, hydro::BlockCalls& c, int) {
        m.initial_strength(b, c);
        return hydro::BlockFailure{};
      });
    }
  }
}

void fill_velocities(Host2d& h) {
  State2d& s = h.state;
  for (std::size_t n = 0; n < s.r.size(); ++n)
    for (const Region2d& g : h.setup.regions) {
      if (!region_holds(g, s.r[n], s.z[n])) continue;
      s.ur[n] = g.ur;
      s.uz[n] = g.uz;
      if (g.velocity == VelocityField::kCylindrical) {
        s.ur[n] = s.r[n] > 0.0 ? -g.speed : 0.0;
        s.uz[n] = 0.0;
      } else if (g.velocity == VelocityField::kSpherical) {
        const double dz = s.z[n] - g.z_centre, d = std::hypot(s.r[n], dz);
        s.ur[n] = d > 0.0 ? -g.speed * s.r[n] / d : 0.0;
        s.uz[n] = d > 0.0 ? -g.speed * dz / d : 0.0;
      }
    }
  constrain_velocities(h.setup, s.mesh, s.ur.data(), s.uz.data());
}

/// An inflow side's exterior: p_in + Z u_in into the side's p_ext entries (n of them from
/// `p_ext`), Z = sqrt(rho usm) of the inflow state (the material's own inflow state, as in 1D).
void record_inflow(Host2d& h, Side side, double* p_ext, int n) {
  const int k = static_cast<int>(side);
  const Inflow2d& in = h.setup.inflow[k];
  if (in.material < 0 || in.material >= h.nmat())
    throw std::invalid_argument(
        fmt::format("inflow side {}: material {} does not exist", k + 1, in.material));
  Region2d state;
  state.material = in.material;
  state.rho = in.rho;
  state.p = in.p;
  state.e = in.e;
  state.T = in.T;
  hydro::InflowState out;
  if (const std::string refused = h.materials[in.material].model->inflow(state_of(state), out);
      !refused.empty())
    throw std::invalid_argument(fmt::format("inflow side {}: {}", k + 1, refused));
  const double z = std::sqrt(in.rho * out.usm);
  h.work.z_side[k] = z;
  hydro::BoundarySide& edge = h.work.inflow_edge[k];
  edge.kind = hydro::BoundaryKind::kInflow;
  edge.material = in.material;
  edge.rho = in.rho;
  edge.e = out.e;
  edge.p = out.p;
  edge.T = out.T;
  edge.cs = out.cs;
  edge.usm = out.usm;
  edge.u_ext = (k % 2 == 0 ? 1.0 : -1.0) * in.speed;  // into the mesh: +r / +z at the low sides
  edge.xv.clear();
  for (const hydro::ExtraVariable& v : h.materials[in.material].vars) edge.xv.push_back(v.init);
  for (int a = 0; a < n; ++a) p_ext[a] = out.p + z * in.speed;
}

/// The boundary cells' initial pressures (the transmissive sides' exterior), and the inflow
/// sides' exterior.
void record_exterior(Host2d& h) {
  const RzMesh& m = h.state.mesh;
  auto pressure = [&](int c) {
    double p = 0.0;
    for (const auto& f : h.state.mats)
      if (f.present(c)) p += f.vol[c] / m.cell_volume(c % m.nr, c / m.nr) * f.p[c];
    return p;
  };
  for (int j = 0; j < m.nz; ++j) {
    h.work.p_ext[j] = pressure(m.cell(0, j));
    h.work.p_ext[m.nz + j] = pressure(m.cell(m.nr - 1, j));
  }
  for (int i = 0; i < m.nr; ++i) {
    h.work.p_ext[2 * m.nz + i] = pressure(m.cell(i, 0));
    h.work.p_ext[2 * m.nz + m.nr + i] = pressure(m.cell(i, m.nz - 1));
  }
  double* p = h.work.p_ext.data();
  double* const starts[4] = {p, p + m.nz, p + 2 * m.nz, p + 2 * m.nz + m.nr};
  for (int k = 0; k < 4; ++k)
    if (h.setup.sides[k] == Boundary2d::kInflow)
      record_inflow(h, static_cast<Side>(k), starts[k], k < 2 ? m.nz : m.nr);
}

}  // namespace

Host2d make_host2d(const Setup2d& setup) {
  check_setup(setup);
  Host2d h;
  h.setup = setup;
  h.materials = build_materials2d(setup);
  check_densities(h);
  State2d& s = h.state;
  s.mesh =
      make_uniform_mesh(setup.geometry, setup.r0, setup.r1, setup.nr, setup.z0, setup.z1, setup.nz);
  const RzMesh& m = s.mesh;
  const auto nn = static_cast<std::size_t>(m.nodes());
  s.r.resize(nn);
  s.z.resize(nn);
  for (int j = 0; j <= m.nz; ++j)
    for (int i = 0; i <= m.nr; ++i) {
      s.r[m.node(i, j)] = m.r[i];
      s.z[m.node(i, j)] = m.z[j];
    }
  s.ur.assign(nn, 0.0);
  s.uz.assign(nn, 0.0);
  s.q.assign(static_cast<std::size_t>(m.cells()), 0.0);
  s.mats.resize(setup.materials.size());
  for (std::size_t k = 0; k < s.mats.size(); ++k) s.mats[k].resize(m.cells(), h.materials[k].nxv());
  resize_work(h);
  std::vector<std::vector<double>> temperature(h.materials.size());
  for (int k = 0; k < h.nmat(); ++k)
    if (h.materials[k].model->starts_from_temperature())
      temperature[k].assign(static_cast<std::size_t>(m.cells()), 0.0);
  fill_cells(h, temperature);
  place_materials2d(h);
  fill_velocities(h);
  initial_thermo(h, temperature);
  record_exterior(h);
  const Totals2d t = totals(s);
  s.initial_mass = t.mass;
  s.initial_energy = t.total();
  h.snapshot = s;
  return h;
}

void use_threads2d(Host2d& h, int threads) {
  if (threads < 1 || threads > 64)
    throw std::invalid_argument(fmt::format("threads: {} (1 .. 64)", threads));
  h.pool = threads > 1 ? std::make_shared<hydro::BlockPool>(threads) : nullptr;
  for (int k = 0; k < h.nmat(); ++k)
    if (calls_from_one_thread(h, k)) h.materials[k].model->use_pool(h.pool);
}

}  // namespace ver::hydro2d
