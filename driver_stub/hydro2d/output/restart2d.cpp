#include "driver_stub/hydro2d/output/restart2d.hpp"

#include <fmt/format.h>

#include <cstring>

#include "driver_stub/hydro/input/deck_lexer.hpp"

namespace ver::hydro2d {

namespace {

constexpr char kMagic[8] = {'V', 'E', 'R', 'H', 'Y', 'D', '2', 'D'};
constexpr std::uint32_t kFormat = 1;
constexpr std::size_t kHeader = sizeof kMagic + sizeof kFormat;

using Writer = hydro::DumpWriter;
using Reader = hydro::DumpReader;

const char* geometry_name(Geometry g) {
  return g == Geometry::kAxisymmetric ? "axisymmetric" : "planar";
}

void put_field(Writer& w, const hydro::MaterialField& f) {
  w.pod(f.nxv);
  for (const auto* a : {&f.vol, &f.mass, &f.rho, &f.e, &f.p, &f.T, &f.cs, &f.usm, &f.s, &f.xv})
    w.vec(*a);
}

void get_field(Reader& r, hydro::MaterialField& f, const std::string& material) {
  const std::size_t n = f.vol.size();
  if (const int nxv = r.pod<int>(); nxv != f.nxv)
    throw DumpError(fmt::format("{}: material '{}' has {} extra variables in the dump, {} here",
                                r.name(), material, nxv, f.nxv));
  for (auto* a : {&f.vol, &f.mass, &f.rho, &f.e, &f.p, &f.T, &f.cs, &f.usm})
    *a = r.vec<double>(n, "a material array");
  f.s = r.vec<double>(6 * n, "a stress deviator");
  f.xv = r.vec<double>(static_cast<std::size_t>(f.nxv) * n, "an extra-variable array");
}

/// The set-up's identity, checked first on reading with a message per part.
void put_identity(Writer& w, const Host2d& h, const Series2d& series) {
  w.pod(setup_hash2d(h.setup));
  w.pod(series.deck_hash);
  const RzMesh& m = h.state.mesh;
  w.pod(static_cast<int>(m.geometry));
  w.pod(m.nr);
  w.pod(m.nz);
  w.vec(m.r);
  w.vec(m.z);
  w.pod(h.nmat());
  for (int k = 0; k < h.nmat(); ++k) {
    w.str(h.setup.materials[k].name);
    w.vec(material_constants2d(h.setup, k));
  }
}

void check_identity(Reader& r, const Host2d& h, const Series2d& series) {
  const std::string& name = r.name();
  const auto setup_hash = r.pod<std::uint64_t>();
  const auto deck_hash = r.pod<std::uint64_t>();
  const RzMesh& m = h.state.mesh;
  const auto geometry = r.pod<int>();
  const int nr = r.pod<int>(), nz = r.pod<int>();
  if (geometry != static_cast<int>(m.geometry) || nr != m.nr || nz != m.nz)
    throw DumpError(
        fmt::format("{}: the mesh differs: the dump has {} x {} cells ({}), this "
                    "set-up {} x {} ({})",
                    name, nr, nz, geometry_name(static_cast<Geometry>(geometry)), m.nr, m.nz,
                    geometry_name(m.geometry)));
  const auto r_nodes = r.vec<double>(m.r.size(), "the mesh's r"),
             z_nodes = r.vec<double>(m.z.size(), "the mesh's z");
  if (r_nodes != m.r || z_nodes != m.z)
    throw DumpError(
        fmt::format("{}: the mesh differs: the node coordinates are not this "
                    "set-up's (r from {} to {} cm, z from {} to {} cm in the dump)",
                    name, r_nodes.front(), r_nodes.back(), z_nodes.front(), z_nodes.back()));
  const int nmat = r.pod<int>();
  if (nmat != h.nmat())
    throw DumpError(
        fmt::format("{}: the dump has {} materials, this set-up {}", name, nmat, h.nmat()));
  for (int k = 0; k < nmat; ++k) {
    const std::string material = r.str();
    const std::string& here = h.setup.materials[k].name;
    if (material != here)
      throw DumpError(fmt::format("{}: material {} is '{}' in the dump, '{}' in this set-up", name,
                                  k + 1, material, here));
    const auto constants = material_constants2d(h.setup, k);
    if (r.vec<double>(constants.size(), "a material's constants") != constants)
      throw DumpError(
          fmt::format("{}: the constants of material '{}' differ from the dump's", name, here));
  }
  if (setup_hash != setup_hash2d(h.setup))
    throw DumpError(fmt::format(
        "{}: written for another set-up (its sides, controls or regions differ: set-up hash "
        "{:016x}, this set-up {:016x})",
        name, setup_hash, setup_hash2d(h.setup)));
  if (deck_hash != series.deck_hash)
    throw DumpError(
        fmt::format("{}: written for another deck (deck hash {:016x}, this deck {:016x})", name,
                    deck_hash, series.deck_hash));
}

void put_state(Writer& w, const State2d& s) {
  w.pod(s.t);
  w.pod(s.cycle);
  w.pod(s.dt_prev);
  for (const auto* a : {&s.r, &s.z, &s.ur, &s.uz, &s.q}) w.vec(*a);
  for (const auto& f : s.mats) put_field(w, f);
  w.pod(s.balance);
  w.pod(s.counters);
  w.pod(s.initial_mass);
  w.pod(s.initial_energy);
}

void get_state(Reader& r, const Host2d& h, State2d& s) {
  s.t = r.pod<double>();
  s.cycle = r.pod<long>();
  s.dt_prev = r.pod<double>();
  const std::size_t nodes = s.r.size(), cells = s.q.size();
  s.r = r.vec<double>(nodes, "a node array");
  s.z = r.vec<double>(nodes, "a node array");
  s.ur = r.vec<double>(nodes, "a node array");
  s.uz = r.vec<double>(nodes, "a node array");
  s.q = r.vec<double>(cells, "a cell array");
  for (int k = 0; k < h.nmat(); ++k) get_field(r, s.mats[k], h.setup.materials[k].name);
  s.balance = r.pod<hydro::Balance>();
  s.counters = r.pod<hydro::Counters>();
  s.initial_mass = r.pod<double>();
  s.initial_energy = r.pod<double>();
}

void put_series(Writer& w, const Series2d& series) {
  w.str(series.run_id);
  w.str(series.stem);
  w.pod(series.edits_done);
  w.pod(series.next_restart);
  w.pod(static_cast<std::uint64_t>(series.entries.size()));
  for (const auto& e : series.entries) {
    w.pod(e.time);
    w.str(e.file);
  }
  const Tracers2d& tr = series.tracers;
  w.pod(static_cast<std::uint64_t>(tr.r.size()));
  for (const auto* a : {&tr.r, &tr.z, &tr.r_start, &tr.z_start, &tr.t_left}) w.vec(*a);
  w.vec(tr.cell);
  for (const auto& hist : tr.history) w.vec(hist);
  w.pod(tr.interval);
  w.pod(tr.next_record);
}

void get_series(Reader& r, Series2d& series) {
  series.run_id = r.str();
  series.stem = r.str();
  series.edits_done = r.pod<int>();
  series.next_restart = r.pod<long>();
  const auto entries = r.pod<std::uint64_t>();
  series.entries.clear();
  for (std::uint64_t k = 0; k < entries; ++k) {
    PvdEntry e;
    e.time = r.pod<double>();
    e.file = r.str();
    series.entries.push_back(std::move(e));
  }
  Tracers2d tr;
  const auto n = static_cast<std::size_t>(r.pod<std::uint64_t>());
  for (auto* a : {&tr.r, &tr.z, &tr.r_start, &tr.z_start, &tr.t_left})
    *a = r.vec<double>(n, "the tracers");
  tr.cell = r.vec<int>(n, "the tracers");
  for (std::size_t k = 0; k < n; ++k) tr.history.push_back(r.vec_any<double>());
  tr.interval = r.pod<double>();
  tr.next_record = r.pod<double>();
  series.tracers = std::move(tr);
}

}  // namespace

std::vector<double> material_constants2d(const Setup2d& setup, int k) {
  const Material2d& m = setup.materials[k];
  if (!m.model) return {m.gamma, m.cv};
  std::vector<double> flat;  // a host material's own constants (VER: UI and DC)
  for (const std::vector<double>& part : m.model->dump_constants())
    flat.insert(flat.end(), part.begin(), part.end());
  return flat;
}

std::uint64_t setup_hash2d(const Setup2d& s) {
  std::string text = fmt::format("geometry {} r {:.17g} {:.17g} z {:.17g} {:.17g} cells {} {}\n",
                                 geometry_name(s.geometry), s.r0, s.r1, s.z0, s.z1, s.nr, s.nz);
  text += "sides";
  for (const Boundary2d b : s.sides) text += fmt::format(" {}", static_cast<int>(b));
  const Control2d& c = s.control;
  text += fmt::format("\ncontrol {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} {:.17g} {:.17g} {}\n",
                      c.cfl, c.q_quad, c.q_lin, c.limiter ? 1 : 0, c.dv_max, c.dt_initial, c.dt_max,
                      c.dt_growth, c.retries);
  text += fmt::format("eulerian {} {:.17g} {} {} block {}\n", c.eulerian ? 1 : 0, c.vf_min,
                      c.debar ? 1 : 0, c.lvira ? 1 : 0, c.block);
  // only when set: the hash, and so the dumps, of the set-ups without it stay what they were
  if (c.mf_min > 0.0) text += fmt::format("mfmin {:.17g}\n", c.mf_min);
  text += fmt::format("forces {}\n", c.area_weighted ? "area-weighted" : "control-volume");
  for (const Region2d& g : s.regions)
    text += fmt::format(
        "region {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} "
        "{:.17g} {:.17g}\n",
        g.material, g.r_lo, g.r_hi, g.z_lo, g.z_hi, g.rho, g.p, g.e, static_cast<int>(g.velocity),
        g.ur, g.uz, g.speed, g.z_centre);
  for (const Region2d& g : s.regions)
    text += fmt::format("shape {} {:.17g} {:.17g} {:.17g} T {:.17g}\n", static_cast<int>(g.shape),
                        g.r_c, g.z_c, g.radius, g.T);
  for (const Inflow2d& in : s.inflow)
    text += fmt::format("inflow {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", in.material, in.rho,
                        in.p, in.e, in.T, in.speed);
  for (const Material2d& m : s.materials) text += "material " + m.name + "\n";
  return hydro::fnv1a(text);
}

std::string dump_bytes2d(const Host2d& h, const Series2d& series) {
  Writer w;
  w.buffer().append(kMagic, sizeof kMagic);
  w.pod(kFormat);
  put_identity(w, h, series);
  put_state(w, h.state);
  put_series(w, series);
  const std::uint64_t sum = hydro::fnv1a(std::string_view(w.buffer()).substr(kHeader));
  w.pod(sum);
  return std::move(w.buffer());
}

void write_dump2d(const Host2d& h, const Series2d& series, const std::filesystem::path& file) {
  hydro::write_dump_file(file, dump_bytes2d(h, series));
}

void read_dump_bytes2d(Host2d& h, Series2d& series, const std::string& buf,
                       const std::string& name) {
  if (buf.size() < kHeader + sizeof(std::uint64_t) ||
      std::memcmp(buf.data(), kMagic, sizeof kMagic) != 0)
    throw DumpError(name + ": not a ver 2D hydro restart dump");
  std::uint32_t format = 0;
  std::memcpy(&format, buf.data() + sizeof kMagic, sizeof format);
  if (format != kFormat)
    throw DumpError(
        fmt::format("{}: 2D dump format {} (this program reads {})", name, format, kFormat));
  const std::size_t end = buf.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, buf.data() + end, sizeof stored);
  if (hydro::fnv1a(std::string_view(buf).substr(kHeader, end - kHeader)) != stored)
    throw DumpError(name + ": checksum mismatch: the dump is corrupted or truncated");
  Reader r(buf, kHeader, end, name);
  check_identity(r, h, series);
  State2d s = h.state;  // the set-up's shapes, replaced value by value
  get_state(r, h, s);
  Series2d read = series;
  get_series(r, read);
  if (!r.at_end()) throw DumpError(name + ": unexpected data at the end of the dump");
  h.state = std::move(s);
  h.snapshot = h.state;
  series = std::move(read);
}

void read_dump2d(Host2d& h, Series2d& series, const std::filesystem::path& file) {
  read_dump_bytes2d(h, series, hydro::read_dump_file(file), file.string());
}

}  // namespace ver::hydro2d
