#include "driver_stub/hydro2d/input/deck2d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "driver_stub/hydro/input/deck_blocks.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/deck_lexer.hpp"
#include "driver_stub/hydro/input/deck_reader.hpp"
#include "driver_stub/hydro/materials/material.hpp"
#include "driver_stub/hydro/materials/material_kind.hpp"
#include "driver_stub/hydro2d/cycle/fill2d.hpp"
#include "driver_stub/hydro2d/input/deck2d_tracer.hpp"
#include "driver_stub/hydro2d/mesh/rz_mesh.hpp"

namespace ver::hydro2d {

namespace {

using hydro::Cursor;
using hydro::DeckErrors;
using hydro::Token;

constexpr double kInf = std::numeric_limits<double>::infinity();
const hydro::Range kAny{-kInf, kInf, true, true};

constexpr std::array<std::string_view, 7> kMesh2dKeys{"geometry", "r0", "r1", "z0",
                                                      "z1",       "nr", "nz"};
constexpr std::array<std::string_view, 11> kMeshKeys{
    "geometry", "r0", "r1", "z0", "z1", "nr", "nz", "rlow", "rhigh", "zlow", "zhigh"};
constexpr std::array<std::string_view, 4> kSideKeys{"rlow", "rhigh", "zlow", "zhigh"};
constexpr std::array<std::string_view, 6> kStateKeys{"material", "density", "temperature",
                                                     "pressure", "energy",  "velocity"};
constexpr std::array<std::string_view, 9> kPackageKeys{"box",     "disk",        "material",
                                                       "density", "temperature", "pressure",
                                                       "energy",  "velocity",    "endpackage"};

bool one_of(std::string_view word, std::span<const std::string_view> words) {
  for (const auto w : words)
    if (w == word) return true;
  return false;
}

/// Where the parse keeps what the checks after it need.
struct Parse {
  Deck2d out;
  std::array<int, 4> side_lines{};           // the line of each side key (0: not given)
  std::array<hydro::StateSpec, 4> inflow{};  // the inflow sides' states (deck numbers)
  std::vector<hydro::StateSpec> states;      // the packages' states (deck numbers)
  std::vector<int> package_lines;
  bool rlow_given = false;
};

Boundary2d side_kind(Cursor& in, const Token& key) {
  const Token& v = in.word(key);
  if (v.lower == "axis") return Boundary2d::kAxis;
  if (v.lower == "wall") return Boundary2d::kWall;
  if (v.lower == "free") return Boundary2d::kFree;
  if (v.lower == "transmissive") return Boundary2d::kTransmissive;
  if (v.lower == "inflow") return Boundary2d::kInflow;
  hydro::deck_fail(in.file(), v.line, key.text,
                   fmt::format("'{}' is not a side (allowed: axis, wall, free, transmissive, "
                               "inflow)",
                               v.text));
}

/// The state keys after `zlow = inflow` (up to the next mesh key).
void inflow_state(Cursor& in, const Token& side, hydro::StateSpec& st) {
  std::set<std::string> seen;
  while (!in.done() && one_of(in.peek().lower, kStateKeys)) {
    const Token& key = in.next();
    in.once(key, seen, fmt::format("the inflow of side {}", side.text));
    hydro::parse_state_key(in, key, st);
  }
  if (seen.count("material") == 0 || seen.count("density") == 0)
    hydro::deck_fail(in.file(), side.line, side.text,
                     "an inflow side needs its state: inflow material N density RHO [temperature "
                     "T | pressure P | energy E] velocity U (cm/s into the mesh)");
}

void parse_mesh2d(std::string_view file, const hydro::Block& block, Parse& p) {
  Cursor in = Cursor::of_block(file, block);
  Setup2d& s = p.out.setup;
  std::set<std::string> seen;
  const std::size_t before = in.errors();
  in.each_key(kMeshKeys, [&](const Token& key) {
    const std::string& k = key.lower;
    in.once(key, seen, "block 'mesh'");
    if (k == "geometry") {
      const Token& v = in.word(key);
      if (v.lower == "rz" || v.lower == "axisymmetric" || v.lower == "cylindrical") {
        s.geometry = Geometry::kAxisymmetric;
      } else if (v.lower == "planar" || v.lower == "xy") {
        s.geometry = Geometry::kPlanar;
      } else {
        hydro::deck_fail(file, v.line, key.text,
                         fmt::format("'{}' is not a geometry (allowed: rz, planar)", v.text));
      }
    } else if (k == "r0") {
      s.r0 = in.number(key, kAny);
    } else if (k == "r1") {
      s.r1 = in.number(key, kAny);
    } else if (k == "z0") {
      s.z0 = in.number(key, kAny);
    } else if (k == "z1") {
      s.z1 = in.number(key, kAny);
    } else if (k == "nr") {
      s.nr = static_cast<int>(in.integer(key, 1, 100'000));
    } else if (k == "nz") {
      s.nz = static_cast<int>(in.integer(key, 1, 100'000));
    } else if (one_of(k, kSideKeys)) {
      int side = 0;
      while (kSideKeys[static_cast<std::size_t>(side)] != k) ++side;
      p.side_lines[side] = key.line;
      s.sides[side] = side_kind(in, key);
      if (s.sides[side] == Boundary2d::kInflow) inflow_state(in, key, p.inflow[side]);
    } else {
      in.unknown(key, "mesh (2D)",
                 "geometry, r0, r1, z0, z1 (cm), nr, nz, rlow, rhigh, zlow, zhigh (axis, wall, "
                 "free, transmissive, inflow STATE)");
    }
  });
  for (const char* need : {"r1", "z1", "nr", "nz"})
    if (seen.count(need) == 0) in.report(block.line, need, "required in a 2D block 'mesh'");
  p.rlow_given = seen.count("rlow") > 0;
  for (int k = 1; k < 4; ++k)
    if (s.sides[k] == Boundary2d::kAxis)
      in.report(p.side_lines[k], kSideKeys[k], "only the r-low side can be the axis");
  if (in.errors() != before) return;  // the rules below read values that may have failed
  if (!(s.r1 > s.r0))
    in.report(block.line, "r1", fmt::format("r1 = {} must be greater than r0 = {}", s.r1, s.r0));
  if (!(s.z1 > s.z0))
    in.report(block.line, "z1", fmt::format("z1 = {} must be greater than z0 = {}", s.z1, s.z0));
  const bool rz = s.geometry == Geometry::kAxisymmetric;
  if (rz && s.r0 < 0.0)
    in.report(block.line, "r0", fmt::format("r0 = {} < 0 in rz geometry", s.r0));
  const bool on_axis = rz && s.r0 == 0.0;
  if (!p.rlow_given) s.sides[0] = on_axis ? Boundary2d::kAxis : Boundary2d::kWall;
  if (on_axis && s.sides[0] != Boundary2d::kAxis)
    in.report(p.side_lines[0], "rlow", "in rz geometry with r0 = 0 the r-low side is the axis");
  if (!on_axis && s.sides[0] == Boundary2d::kAxis)
    in.report(p.side_lines[0], "rlow", "the axis is the r-low side of an rz mesh with r0 = 0");
}

/// The package's required keys and its one thermal key.
void check_package_state(const Cursor& in, int line, std::string_view what,
                         const hydro::StateSpec& s, const std::set<std::string>& given) {
  if (given.count("material") == 0)
    in.report(line, "material", fmt::format("required in {}", what));
  if (given.count("density") == 0) in.report(line, "density", fmt::format("required in {}", what));
  const int n =
      int{s.temperature.has_value()} + int{s.pressure.has_value()} + int{s.energy.has_value()};
  if (n > 1)
    in.report(line, "temperature",
              fmt::format("give at most one of temperature, pressure, energy in {}", what));
}

void parse_diatom2d(std::string_view file, const hydro::Block& block, Parse& p) {
  Cursor in = Cursor::of_block(file, block);
  in.each_key({"package"}, [&](const Token& open) {
    if (open.lower != "package") in.unknown(open, "diatom (2D)", "package NAME ... endpackage");
    const std::string name = in.word(open).text;
    const std::string what = fmt::format("package '{}'", name);
    Region2d g;
    hydro::StateSpec st;
    std::set<std::string> seen;
    bool shape = false;
    const std::size_t before = in.errors();
    while (true) {
      if (in.done())
        hydro::deck_fail(file, open.line, open.text,
                         fmt::format("package '{}' is not closed by endpackage", name));
      const Token& key = in.next();
      if (key.lower == "endpackage") break;
      in.guard(key, kPackageKeys, [&] {
        in.once(key, seen, what, key.lower == "disk" ? "box" : "");
        if (key.lower == "box") {
          g.shape = Shape2d::kBox;
          g.r_lo = in.number(key, kAny);
          g.r_hi = in.number(key, kAny);
          g.z_lo = in.number(key, kAny);
          g.z_hi = in.number(key, kAny);
          shape = true;
          if (!(g.r_hi > g.r_lo && g.z_hi > g.z_lo))
            hydro::deck_fail(file, key.line, key.text,
                             fmt::format("{}: box R0 R1 Z0 Z1 needs R1 > R0 and Z1 > Z0 (got {} "
                                         "{} {} {})",
                                         what, g.r_lo, g.r_hi, g.z_lo, g.z_hi));
        } else if (key.lower == "disk") {
          g.shape = Shape2d::kDisk;
          g.r_c = in.number(key, kAny);
          g.z_c = in.number(key, kAny);
          g.radius = in.number(key, {0.0, kInf, true, true});
          shape = true;
        } else if (key.lower == "velocity") {
          g.ur = in.number(key, kAny);
          g.uz = in.number(key, kAny);
        } else if (!hydro::parse_state_key(in, key, st)) {
          in.unknown(key, "package (2D)",
                     "box R0 R1 Z0 Z1, disk RC ZC RADIUS (cm), material, density (g/cm3), "
                     "temperature (eV), pressure (dyn/cm2), energy (erg/g), velocity UR UZ "
                     "(cm/s), endpackage");
        }
      });
    }
    if (!shape && in.errors() == before)
      in.report(open.line, open.text,
                fmt::format("{} needs its region (box R0 R1 Z0 Z1 or disk RC ZC RADIUS)", what));
    check_package_state(in, open.line, what, st, seen);
    g.material = st.material;
    g.rho = st.density;
    if (st.energy) g.e = *st.energy;
    if (st.temperature) g.T = *st.temperature;
    if (st.pressure) g.p = *st.pressure;
    p.out.setup.regions.push_back(g);
    p.out.region_names.push_back(name);
    p.states.push_back(st);
    p.package_lines.push_back(open.line);
  });
}

/// The control block without its 2D keys, which are read into `c`: `limiter = on | off` (the
/// edge viscosity's limiter, on by default; off: the 1D host's viscosity without a limiter),
/// `areaforces = on | off` (the area-weighted forces of lagrangian/area_forces2d.hpp, off by
/// default: the control-volume forces) and `mfmin = X` (the remap's smallest mass fraction,
/// remap/trace_discard.hpp; 0, the default: none); the rest is the 1D host's control block.
hydro::Block control_without_2d_keys(std::string_view file, const hydro::Block& block,
                                     Control2d& c) {
  hydro::Block rest = block;
  rest.lines.clear();
  std::set<std::string> seen;
  for (const hydro::DeckLine& line : block.lines) {
    hydro::DeckLine kept{line.number, {}};
    for (std::size_t t = 0; t < line.tokens.size(); ++t) {
      const Token& key = line.tokens[t];
      if (key.lower == "mfmin") {
        std::vector<Token> words{key};
        if (t + 1 < line.tokens.size()) words.push_back(line.tokens[++t]);
        try {
          Cursor in(file, words, line.number);
          in.next();
          in.once(key, seen, "block 'control'");
          c.mf_min = in.number(key, {0.0, 1e-3});
        } catch (const hydro::DeckError& e) {
          if (block.errors == nullptr) throw;
          block.errors->add(e.what());
        }
        continue;
      }
      bool* target = key.lower == "limiter"      ? &c.limiter
                     : key.lower == "areaforces" ? &c.area_weighted
                                                 : nullptr;
      if (target == nullptr) {
        kept.tokens.push_back(key);
        continue;
      }
      const std::string value = t + 1 < line.tokens.size() ? line.tokens[t + 1].lower : "";
      if (value == "on" || value == "off") {
        *target = value == "on";
      } else if (block.errors != nullptr) {
        block.errors->add(line.number, key.text,
                          fmt::format("'{}' is not a switch (allowed: on, off)", value));
      }
      ++t;
    }
    if (!kept.tokens.empty()) rest.lines.push_back(std::move(kept));
  }
  return rest;
}

/// The 2D host's controls from the deck's control block (the 2D defaults where not given).
void control_of(const hydro::Control& c, Control2d& out) {
  out.cfl = c.cfl;
  if (c.given.count("qquad") > 0) out.q_quad = c.q_quad;
  if (c.given.count("qlin") > 0) out.q_lin = c.q_lin;
  if (c.given.count("dtinit") > 0) out.dt_initial = c.dt_initial;
  if (c.given.count("dvmax") > 0) out.dv_max = c.dv_max;  // else the 2D default
  out.dt_max = c.dt_max;
  out.dt_growth = c.dt_growth;
  out.retries = c.retries;
  out.block = c.block;
  out.eulerian = c.mode == hydro::Mode::kEulerian;  // the remap after every Lagrangian step
  out.vf_min = c.vf_min;
  out.debar = c.debar;
}

const hydro::EosEntry* find_eos(const hydro::Deck& d, int id) {
  for (const auto& e : d.eos)
    if (e.id == id) return &e;
  return nullptr;
}

/// The rules of a 2D deck between its blocks (the 1D host's on the materials and packages,
/// then the inflows' materials, the mode and the mesh's cells against the packages).
void check_deck2d(Parse& p, DeckErrors& errors, std::set<std::string> unclean) {
  hydro::Deck& d = p.out.deck;
  const Setup2d& s = p.out.setup;
  for (std::size_t g = 0; g < p.states.size(); ++g) {
    hydro::Insert ins;
    ins.name = p.out.region_names[g];
    ins.line = p.package_lines[g];
    ins.state = p.states[g];
    d.inserts.push_back(ins);
  }
  // the 1D rules on the materials, packages and edit times; its mesh and boundary rules are 1D
  unclean.insert("mesh");
  unclean.insert("boundary");
  unclean.insert("tracer");
  const bool eos_clean = unclean.count("eos") == 0;
  hydro::check_deck(d, errors, unclean);
  if (eos_clean && unclean.count("mesh2d") == 0)
    for (int k = 0; k < 4; ++k) {
      if (s.sides[k] != Boundary2d::kInflow) continue;
      const hydro::StateSpec& st = p.inflow[k];
      const hydro::EosEntry* e = find_eos(d, st.material);
      if (e == nullptr) {
        errors.add(p.side_lines[k], kSideKeys[k],
                   fmt::format("inflow: material {} has no line in the eos block", st.material));
        continue;
      }
      try {
        e->kind->check_state(d, *e, p.side_lines[k], st, "inflow", true);
      } catch (const hydro::DeckError& error) {
        errors.add(error.what());
      }
    }
  if (unclean.count("mesh2d") == 0 && unclean.count("diatom") == 0)
    for (std::size_t g = 0; g < s.regions.size(); ++g) {
      const Region2d& r = s.regions[g];
      const bool box = r.shape == Shape2d::kBox;
      const double dr = std::max({s.r0 - r.r_c, r.r_c - s.r1, 0.0});
      const double dz = std::max({s.z0 - r.z_c, r.z_c - s.z1, 0.0});
      const bool meets = box ? r.r_hi > s.r0 && r.r_lo < s.r1 && r.z_hi > s.z0 && r.z_lo < s.z1
                             : std::hypot(dr, dz) < r.radius;
      if (!meets)
        errors.add(p.package_lines[g], "package",
                   fmt::format("package '{}' holds no part of the mesh [{}, {}] x [{}, {}] cm",
                               p.out.region_names[g], s.r0, s.r1, s.z0, s.z1));
    }
  // Lagrangian mode: the packages fill the mesh (no void, as in 1D); Eulerian mode: what no
  // package fills is void (cycle/fill2d.hpp)
  if (unclean.count("mesh2d") == 0 && unclean.count("diatom") == 0 &&
      unclean.count("control") == 0 && !s.regions.empty() &&
      d.control.mode == hydro::Mode::kLagrangian) {
    const RzMesh m = make_uniform_mesh(s.geometry, s.r0, s.r1, s.nr, s.z0, s.z1, s.nz);
    std::vector<double> share;
    for (int j = 0; j < m.nz; ++j)
      for (int i = 0; i < m.nr; ++i) {
        const double void_fraction =
            cell_fill(m.geometry, s.regions, m.r[i], m.r[i + 1], m.z[j], m.z[j + 1], share);
        if (void_fraction == 0.0) continue;
        errors.add(
            0, "diatom",
            fmt::format("in Lagrangian mode the packages must fill the mesh (no void; "
                        "void needs mode = eulerian): the cell centred at r = {} cm, "
                        "z = {} cm is {:.3g} void",
                        0.5 * (m.r[i] + m.r[i + 1]), 0.5 * (m.z[j] + m.z[j + 1]), void_fraction));
        return;
      }
  }
}

}  // namespace

bool is_deck2d(std::string_view text) {
  bool in_mesh = false;
  for (const hydro::DeckLine& line : hydro::lex_deck(text))
    for (std::size_t t = 0; t < line.tokens.size(); ++t) {
      const std::string& w = line.tokens[t].lower;
      if (t == 0 && w == "mesh") in_mesh = true;
      if (t == 0 && w == "endmesh") in_mesh = false;
      if (in_mesh && one_of(w, kMesh2dKeys)) return true;
    }
  return false;
}

Deck2d parse_deck2d(std::string_view text, std::string_view file) {
  Parse p;
  hydro::Deck& deck = p.out.deck;
  deck.file = std::string(file);
  deck.hash = hydro::fnv1a(text);
  DeckErrors errors{std::string(file)};
  std::set<std::string> seen, unclean;
  try {
    const std::vector<hydro::Block> blocks =
        hydro::split_blocks(file, hydro::lex_deck(text), &errors);
    const bool layout_clean = errors.count() == 0;
    for (const hydro::Block& b : blocks) {
      const std::size_t before = errors.count();
      try {
        if (b.name != "eos" && b.name != "epdata" && b.name != "diatom" && seen.count(b.name) > 0)
          hydro::deck_fail(file, b.line, b.name, "this block may appear only once");
        seen.insert(b.name);
        if (b.name == "title") {
          for (const auto& line : b.lines)
            for (const auto& t : line.tokens)
              deck.title += (deck.title.empty() ? "" : " ") + t.text;
        } else if (b.name == "control") {
          hydro::parse_control(file, control_without_2d_keys(file, b, p.out.setup.control),
                               deck.control);
        } else if (b.name == "mesh") {
          parse_mesh2d(file, b, p);
        } else if (b.name == "eos") {
          hydro::parse_eos(file, b, deck);
        } else if (b.name == "epdata") {
          hydro::parse_epdata(file, b, deck);
        } else if (b.name == "diatom") {
          parse_diatom2d(file, b, p);
        } else if (b.name == "edit") {
          hydro::parse_edit(file, b, deck.edit);
        } else if (b.name == "tracer") {
          parse_tracer2d(file, b, p.out.tracers);
        } else {
          hydro::deck_fail(file, b.line, b.name,
                           b.name == "boundary"
                               ? "a 2D deck gives its sides in the mesh block (rlow, rhigh, "
                                 "zlow, zhigh)"
                               : "not read in a 2D deck (yet)");
        }
      } catch (const hydro::DeckError& e) {
        errors.add(e.what());
      }
      if (errors.count() > before) unclean.insert(b.name == "mesh" ? "mesh2d" : b.name);
    }
    for (const char* need : {"control", "mesh", "eos", "diatom"})
      if (seen.count(need) == 0) {
        errors.add(0, need, "required block is missing");
        unclean.insert(std::string(need) == "mesh" ? "mesh2d" : need);
      }
    if (layout_clean) check_deck2d(p, errors, unclean);
  } catch (const DeckErrors::Full&) {
  }
  errors.finish();
  control_of(deck.control, p.out.setup.control);
  for (int k = 0; k < 4; ++k) {
    if (p.out.setup.sides[k] != Boundary2d::kInflow) continue;
    const hydro::StateSpec& st = p.inflow[k];
    Inflow2d& in = p.out.setup.inflow[k];
    in.material = st.material;
    in.rho = st.density;
    in.speed = st.velocity;
    if (st.energy) in.e = *st.energy;
    if (st.temperature) in.T = *st.temperature;
    if (st.pressure) in.p = *st.pressure;
  }
  return p.out;
}

Deck2d read_deck2d(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) hydro::deck_fail(file.string(), 0, "", "cannot open the deck file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_deck2d(text.str(), file.string());
}

Setup2d setup_of(const Deck2d& d, const std::string& vp_file) {
  Setup2d s = d.setup;
  const std::vector<hydro::Material> materials = hydro::build_materials(d.deck, vp_file);
  if (materials.size() > static_cast<std::size_t>(hydro::kMaxMaterials))
    hydro::deck_fail(d.deck.file, 0, "eos",
                     fmt::format("at most {} materials", hydro::kMaxMaterials));
  s.materials.clear();
  for (const hydro::Material& m : materials) s.materials.emplace_back(m.name, m.model);
  const auto index = [&](int id, int line, std::string_view key) {
    const int k = hydro::material_index(materials, id);
    if (k < 0)
      hydro::deck_fail(d.deck.file, line, key,
                       fmt::format("material {} has no line in the eos block", id));
    return k;
  };
  for (Region2d& g : s.regions) g.material = index(g.material, 0, "material");
  for (int k = 0; k < 4; ++k)
    if (s.sides[k] == Boundary2d::kInflow)
      s.inflow[k].material = index(s.inflow[k].material, 0, kSideKeys[k]);
  return s;
}

}  // namespace ver::hydro2d
