// The initial state: mesh, materials, inserts (overlap volume fractions; a later package wins
// where packages overlap), node velocities, initial EOS and strength calls, boundaries.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "driver_stub/hydro/cycle/block_pool.hpp"
#include "driver_stub/hydro/cycle/boundary.hpp"
#include "driver_stub/hydro/cycle/diagnostics.hpp"
#include "driver_stub/hydro/cycle/hydro.hpp"
#include "driver_stub/hydro/cycle/thermo.hpp"
#include "driver_stub/hydro/cycle/units.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

void MaterialScratch::resize(int cells, int nxv) {
  const auto n = static_cast<std::size_t>(cells);
  for (auto* a : {&vol_new, &rho_new, &e_star, &p_star, &T_star, &cs_star, &dpdr, &dpdt, &dedr,
                  &dedt, &S, &dpde, &shear})
    a->assign(n, 0.0);
  s_old.assign(6 * n, 0.0);
  d.assign(6 * n, 0.0);
  ist.assign(n, 0);
  nit.assign(3 * n, 0);
  runs.reserve(n / 2 + 1);
  face_vol.assign(n + 1, 0.0);
  for (auto* a : {&acc_vol, &acc_mass, &acc_e}) a->assign(n, 0.0);
  acc_s.assign(6 * n, 0.0);
  acc_xv.assign(static_cast<std::size_t>(nxv) * n, 0.0);
}

namespace {

/// The specific energy of a host material at an insert's state.
double host_energy(const Material& m, const StateSpec& s) {
  if (s.energy) return *s.energy;
  if (m.eos == EosKind::kPAlpha) {
    const PAlpha& pa = m.palpha.model;
    if (s.pressure) return pa.energy_at_pressure(s.density, *s.pressure);
    return pa.energy_at_temperature(s.density, s.temperature.value_or(pa.solid().t0()));
  }
  if (m.eos == EosKind::kIdealGas) {
    if (s.pressure) return m.gas.energy_at_pressure(s.density, *s.pressure);
    return m.gas.energy_at(s.density, s.temperature.value_or(kRoomTemperature));
  }
  if (s.pressure) {  // Mie-Grueneisen is linear in e at fixed rho
    double p = 0.0, T = 0.0, cs = 0.0, dpde = 0.0;
    const double e0 = 0.0;
    m.mg.energy_block(1, &s.density, &e0, &p, &T, &cs, &dpde);
    return (*s.pressure - p) / dpde;
  }
  return m.mg.energy_at(s.density, s.temperature.value_or(m.mg.params().t0));
}

/// Fills material volumes, masses, energies (or VER temperatures) and cell momenta.
void fill_inserts(Hydro& h, std::vector<double>& momentum, std::vector<double>& ver_temperature) {
  const Deck& d = h.deck;
  const int n = h.cells();
  for (int j = 0; j < n; ++j) {
    const double a = h.state.x[j], b = h.state.x[j + 1];
    // breakpoints of the packages inside the cell; each piece belongs to the last package
    // that covers its middle
    std::vector<double> cuts{a, b};
    for (const auto& ins : d.inserts)
      for (const double x : {ins.x_lo, ins.x_hi})
        if (x > a && x < b) cuts.push_back(x);
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double lo = cuts[c], hi = cuts[c + 1], mid = 0.5 * (lo + hi), len = hi - lo;
      if (!(len > 0.0)) continue;
      const Insert* owner = nullptr;
      for (const auto& ins : d.inserts)
        if (mid >= ins.x_lo && mid <= ins.x_hi) owner = &ins;
      if (owner == nullptr) continue;  // void
      const int k = material_index(h.materials, owner->state.material);
      const Material& m = h.materials[k];
      MaterialField& f = h.state.mats[k];
      const double mass = owner->state.density * len;
      f.vol[j] += len;
      f.mass[j] += mass;
      if (m.eos == EosKind::kVer) {
        ver_temperature[static_cast<std::size_t>(k) * n + j] +=
            mass * owner->state.temperature.value_or(m.ver.t0());
      } else {
        f.e[j] += mass * host_energy(m, owner->state);
      }
      momentum[j] += mass * owner->state.velocity;
    }
  }
}

void check_ver_density(const Hydro& h) {
  for (const auto& ins : h.deck.inserts) {
    const int k = material_index(h.materials, ins.state.material);
    const Material& m = h.materials[k];
    if (m.eos == EosKind::kPAlpha) {
      const double r0 = m.palpha.model.rho0();
      if (std::abs(ins.state.density - r0) > 1e-6 * r0)
        deck_fail(h.deck.file, ins.line, "density",
                  fmt::format("package '{}': density {} differs from the P-alpha material's "
                              "R0 = {} (the row's RHO unless the palpha line sets R0)",
                              ins.name, ins.state.density, r0));
    }
    if (m.eos != EosKind::kVer) continue;
    const double rho0 = m.ver.rho0();
    if (std::abs(ins.state.density - rho0) > 1e-6 * rho0)
      deck_fail(h.deck.file, ins.line, "density",
                fmt::format("package '{}': density {} differs from the VER material's initial "
                            "density RHO = {} (its extra variables start at RHO); set RHO on the "
                            "matep line",
                            ins.name, ins.state.density, rho0));
  }
}

/// VER columns from the registered initial values, the energy from EOSVES when a package gives
/// a temperature, and USM from a VERDRV call with dt = 0.
void start_ver(Hydro& h, int k, const std::vector<double>& temperature) {
  const Material& m = h.materials[k];
  MaterialField& f = h.state.mats[k];
  MaterialScratch& w = h.scratch[k];
  const int n = h.cells();
  find_runs(f.vol, w.runs);
  std::vector<double> T(static_cast<std::size_t>(n), 0.0);
  for (int j = 0; j < n; ++j) {
    if (!f.present(j)) continue;
    for (int r = 0; r < m.nxv(); ++r)
      f.xv[static_cast<std::size_t>(m.nxv()) * j + r] = m.vars[r].init;
    T[j] = temperature[static_cast<std::size_t>(k) * n + j] / f.mass[j];
  }
  if (CycleFailure fail = swap_runs(h, k); fail.failed)
    deck_fail(h.deck.file, 0, m.name, fail.reason);
  for (const Run& r : w.runs) {
    const int a = r.first;
    bool reference = true;
    for (int j = a; j < a + r.count; ++j)
      reference = reference && std::abs(T[j] - m.ver.t0()) <= 1e-12 * m.ver.t0();
    if (!reference) {
      const EosArrays out{f.p.data() + a,    f.T.data() + a,    f.cs.data() + a,
                          w.dpdr.data() + a, w.dpdt.data() + a, w.dedr.data() + a,
                          w.dedt.data() + a, w.S.data() + a,    w.ist.data() + a,
                          w.nit.data() + a};
      const HookResult res =
          m.ver.eos_temperature(r.count, h.nblk(), f.xv.data() + static_cast<long>(m.nxv()) * a,
                                f.rho.data() + a, T.data() + a, f.e.data() + a, out);
      if (!res.ok())
        deck_fail(h.deck.file, 0, m.name, "EOSVES at the initial state: " + res.message);
    }
    const double dt = 0.0;
    const HookResult res = m.ver.lagrangian(
        r.count, h.nblk(), dt, f.rho.data() + a, f.p.data() + a, w.d.data() + 6L * a,
        f.s.data() + 6L * a, f.xv.data() + static_cast<long>(m.nxv()) * a, f.usm.data() + a,
        w.ist.data() + a, w.nit.data() + 3L * a);
    if (!res.ok()) deck_fail(h.deck.file, 0, m.name, "VERDRV at the initial state: " + res.message);
  }
}

}  // namespace

void use_threads(Hydro& h, int threads) {
  h.deck.control.threads = threads;
  auto pool = threads > 1 ? std::make_shared<BlockPool>(threads) : nullptr;
  for (auto& m : h.materials)
    if (m.eos == EosKind::kVer) m.ver.use_pool(pool);
}

Hydro make_hydro(Deck deck, const std::string& vp_file) {
  Hydro h;
  h.deck = std::move(deck);
  h.materials = build_materials(h.deck, vp_file);
  if (h.nmat() > kMaxMaterials)
    deck_fail(h.deck.file, 0, "eos", fmt::format("at most {} materials", kMaxMaterials));
  use_threads(h, h.deck.control.threads);
  State& s = h.state;
  const int n = h.deck.mesh.cells;
  s.cells = n;
  s.x.resize(static_cast<std::size_t>(n) + 1);
  const double dx = (h.deck.mesh.x1 - h.deck.mesh.x0) / n;
  for (int i = 0; i <= n; ++i) s.x[i] = i == n ? h.deck.mesh.x1 : h.deck.mesh.x0 + i * dx;
  s.x_fixed = s.x;
  s.u.assign(s.x.size(), 0.0);
  s.q.assign(static_cast<std::size_t>(n), 0.0);
  s.mats.resize(h.materials.size());
  h.scratch.resize(h.materials.size());
  for (int k = 0; k < h.nmat(); ++k) {
    s.mats[k].resize(n, h.materials[k].nxv());
    h.scratch[k].resize(n, h.materials[k].nxv());
  }
  for (auto* a : {&h.v_old, &h.v_new, &h.sigma, &h.q_new})
    a->assign(static_cast<std::size_t>(n), 0.0);
  for (auto* a :
       {&h.accel, &h.node_mass, &h.u_half, &h.delta, &h.face_mass, &h.node_momentum, &h.node_ke})
    a->assign(s.x.size(), 0.0);
  h.power_lagrange.assign(static_cast<std::size_t>(n), 0.0);
  check_ver_density(h);

  std::vector<double> momentum(static_cast<std::size_t>(n), 0.0);
  std::vector<double> ver_temperature(static_cast<std::size_t>(n) * h.materials.size(), 0.0);
  fill_inserts(h, momentum, ver_temperature);
  std::vector<double> cell_mass(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < h.nmat(); ++k) {
    MaterialField& f = s.mats[k];
    for (int j = 0; j < n; ++j) {
      if (!f.present(j)) continue;
      f.rho[j] = f.mass[j] / f.vol[j];
      if (h.materials[k].eos != EosKind::kVer) f.e[j] /= f.mass[j];
      if (h.materials[k].eos == EosKind::kPAlpha)  // 1/alpha0
        f.xv[static_cast<std::size_t>(f.nxv) * j] = h.materials[k].vars[0].init;
      cell_mass[j] += f.mass[j];
    }
  }
  // node velocities: momentum-weighted from the two neighbouring cells
  for (int i = 0; i <= n; ++i) {
    double m = 0.0, p = 0.0;
    for (const int j : {i - 1, i})
      if (j >= 0 && j < n) {
        m += cell_mass[j];
        p += momentum[j];
      }
    s.u[i] = m > 0.0 ? p / m : 0.0;
  }
  for (int k = 0; k < h.nmat(); ++k)
    if (h.materials[k].eos == EosKind::kVer) start_ver(h, k, ver_temperature);
  // the EOS, then the shear moduli of Steinberg-Guinan at (p, T), then the EOS again for usm
  for (int pass = 0; pass < 2; ++pass) {
    if (CycleFailure fail = finish_thermo(h); fail.failed)
      deck_fail(h.deck.file, 0, h.materials[fail.material].name,
                fmt::format("the initial state fails at cell {}: {}", fail.cell + 1, fail.reason));
    for (int k = 0; k < h.nmat() && pass == 0; ++k) {
      const Material& m = h.materials[k];
      if (m.strength != StrengthKind::kSteinbergGuinan) continue;
      MaterialField& f = s.mats[k];
      MaterialScratch& w = h.scratch[k];
      for (const Run& r : w.runs) {
        const int a = r.first;
        m.sg.update_block(r.count, 0.0, f.rho.data() + a, f.p.data() + a, f.T.data() + a,
                          w.d.data() + 6L * a, f.s.data() + 6L * a,
                          f.xv.data() + static_cast<long>(m.nxv()) * a, m.nxv(),
                          w.shear.data() + a);
      }
    }
  }
  setup_boundary(h, h.deck.left, true, h.left);
  setup_boundary(h, h.deck.right, false, h.right);
  const Totals t = totals(h);
  s.initial_mass = t.mass;
  s.initial_energy = t.internal + t.kinetic;
  h.tracers.x = h.deck.tracers.x;
  h.tracers.history.assign(h.tracers.x.size(), {});
  return h;
}

}  // namespace ver::hydro
