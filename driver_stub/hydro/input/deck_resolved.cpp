#include "driver_stub/hydro/input/deck_resolved.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <utility>

namespace ver::hydro {

namespace {

/// The shortest text that reads back to the same double (the parser's from_chars).
std::string num(double v) {
  return fmt::format("{}", v);
}

/// KEY = VALUE pairs of one line, with the defaulted keys named in a trailing comment.
class KeyLine {
 public:
  explicit KeyLine(const std::set<std::string>& given) : given_(given) {}
  void add(const char* key, double v) { add_text(key, num(v)); }
  void add_text(const char* key, const std::string& v) {
    text_ += fmt::format(" {} = {}", key, v);
    note(key);
  }
  /// A key whose default is "not set" (no value the parser takes): a note only.
  void unset(const char* key, const char* meaning) {
    defaults_ += fmt::format("{}{} ({})", defaults_.empty() ? "" : ", ", key, meaning);
  }
  std::string finish() const {
    return defaults_.empty() ? text_ : fmt::format("{}  $ default: {}", text_, defaults_);
  }

 private:
  void note(const char* key) {
    std::string lower(key);
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (given_.count(lower) == 0)
      defaults_ += fmt::format("{}{}", defaults_.empty() ? "" : ", ", key);
  }
  const std::set<std::string>& given_;
  std::string text_, defaults_;
};

std::string control_line(const Control& c, const char* key, const std::string& value) {
  return fmt::format("  {} = {}{}\n", key, value, c.given.count(key) ? "" : "  $ default");
}

std::string control_block(const Control& c) {
  std::string out = "control\n";
  const auto line = [&](const char* key, const std::string& value) {
    out += control_line(c, key, value);
  };
  line("tstop", num(c.tstop));
  line("cfl", num(c.cfl));
  line("mode", c.mode == Mode::kEulerian ? "eulerian" : "lagrangian");
  line("edit", num(c.edit_interval));
  line("progress", fmt::format("{}", c.progress));
  line("maxcycles", fmt::format("{}", c.max_cycles));
  if (c.dt_initial > 0.0)
    line("dtinit", num(c.dt_initial));
  else
    out += "  $ dtinit: default (0.1 x the CFL step of the initial state)\n";
  if (std::isfinite(c.dt_max))
    line("dtmax", num(c.dt_max));
  else
    out += "  $ dtmax: default (no limit)\n";
  line("dtgrowth", num(c.dt_growth));
  line("qquad", num(c.q_quad));
  line("qlin", num(c.q_lin));
  line("block", fmt::format("{}", c.block));
  line("threads", fmt::format("{}", c.threads));
  line("energy", c.energy == EnergyForm::kExplicit ? "explicit" : "centred");
  line("retries", fmt::format("{}", c.retries));
  line("vfmin", num(c.vf_min));
  line("debar", c.debar ? "on" : "off");
  return out + "endcontrol\n";
}

std::string eos_line(const EosEntry& e) {
  KeyLine k(e.given);
  std::string head;
  switch (e.kind) {
    case EosKind::kMieGruneisen:
      head = fmt::format("mat{} mgrun {}", e.id, e.name);
      k.add("R0", e.mg.rho0);
      k.add("CS", e.mg.c0);
      k.add("S1", e.mg.s);
      k.add("G0", e.mg.gamma0);
      k.add("CV", e.mg.cv);
      k.add("T0", e.mg.t0);
      break;
    case EosKind::kIdealGas:
      head = fmt::format("mat{} ideal {}", e.id, e.name);
      k.add("GAMMA", e.gas.gamma);
      k.add("CV", e.gas.cv);
      break;
    case EosKind::kVer:
      head = fmt::format("mat{} ve {}", e.id, e.name);
      k.add("R0", e.ve.r0);
      k.add("T0", e.ve.t0);
      k.add("CV", e.ve.cv);
      break;
    case EosKind::kPAlpha:
      head = fmt::format("mat{} palpha {}", e.id, e.name);
      if (e.palpha.r0 > 0.0)
        k.add("R0", e.palpha.r0);
      else
        k.unset("R0", "the row's RHO");
      k.add("PE", e.palpha.pe);
      k.add("PS", e.palpha.ps);
      k.add("N", e.palpha.n);
      k.add("CE", e.palpha.ce);
      break;
  }
  return fmt::format("  {}{}\n", head, k.finish());
}

std::string ep_line(const EpEntry& ep) {
  KeyLine k(ep.given);
  std::string head;
  switch (ep.kind) {
    case EpKind::kVer: {
      head = fmt::format("matep {} VER {}", ep.id, ep.name);
      std::string text;
      for (const auto& [key, v] : ep.overrides) text += fmt::format(" {} = {}", key, num(v));
      return fmt::format("  {}{}  $ the other constants: the VP_data row\n", head, text);
    }
    case EpKind::kSteinbergGuinan:
      head = fmt::format("matep {} sg {}", ep.id, ep.name);
      k.add("G0", ep.sg.g0);
      k.add("Y0", ep.sg.y0);
      k.add("YMAX", ep.sg.ymax);
      k.add("BETA", ep.sg.beta);
      k.add("N", ep.sg.n);
      k.add("A", ep.sg.a);
      k.add("B", ep.sg.b);
      k.add("EPSI", ep.sg.eps_i);
      k.add("TMELT", ep.sg.t_melt);
      break;
    case EpKind::kVonMises:
      head = fmt::format("matep {} VM {}", ep.id, ep.name);
      if (ep.vm.g0 > 0.0)
        k.add("G0", ep.vm.g0);
      else
        k.unset("G0", "the row's rho0s b0^2");
      if (ep.vm.y0 >= 0.0)
        k.add("Y0", ep.vm.y0);
      else
        k.unset("Y0", "the row's Y1C");
      break;
  }
  return fmt::format("  {}{}\n", head, k.finish());
}

std::string state_words(const StateSpec& s) {
  std::string out = fmt::format("material {}  density {}", s.material, num(s.density));
  if (s.temperature) out += fmt::format("  temperature {}", num(*s.temperature));
  if (s.pressure) out += fmt::format("  pressure {}", num(*s.pressure));
  if (s.energy) out += fmt::format("  energy {}", num(*s.energy));
  out += fmt::format("  velocity {}", num(s.velocity));
  return out;
}

std::string boundary_line(const char* side, const Boundary& b) {
  const char* kind = b.kind == BoundaryKind::kWall           ? "wall"
                     : b.kind == BoundaryKind::kInflow       ? "inflow"
                     : b.kind == BoundaryKind::kTransmissive ? "transmissive"
                                                             : "free";
  std::string out = fmt::format("  {} {}", side, kind);
  if (b.kind == BoundaryKind::kInflow) out += fmt::format(" {}", state_words(b.inflow));
  out += b.line == 0 ? "  $ default\n" : "\n";
  return out;
}

}  // namespace

std::string resolved_deck(const Deck& d, const std::string& vp_data) {
  std::string out = fmt::format(
      "* Resolved deck of {}: every key with its value; '$ default' marks the keys the deck\n"
      "* left to their defaults. `ver run` on this file repeats the run.\n",
      d.file);
  if (!d.title.empty()) out += fmt::format("title {}\n", d.title);
  out += control_block(d.control);
  out += fmt::format("mesh\n  x0 = {}  x1 = {}  cells = {}\nendmesh\n", num(d.mesh.x0),
                     num(d.mesh.x1), d.mesh.cells);
  out += "eos\n";
  for (const auto& e : d.eos) out += eos_line(e);
  out += "endeos\n";
  if (!d.ep.empty() || !vp_data.empty()) {
    out += "epdata\n";
    if (!vp_data.empty())
      out += fmt::format("  vpdata {}\n",
                         std::filesystem::absolute(vp_data).lexically_normal().string());
    for (const auto& ep : d.ep) out += ep_line(ep);
    out += "endepdata\n";
  }
  out += "diatom\n";
  for (const auto& ins : d.inserts)
    out += fmt::format("  package {}\n    x {} {}  {}\n  endpackage\n", ins.name, num(ins.x_lo),
                       num(ins.x_hi), state_words(ins.state));
  out += "enddiatom\n";
  out += fmt::format("boundary\n{}{}endboundary\n", boundary_line("left", d.left),
                     boundary_line("right", d.right));
  if (!d.tracers.x.empty()) {
    out += "tracer\n";
    for (const double x : d.tracers.x) out += fmt::format("  add {}\n", num(x));
    if (d.tracers.interval > 0.0)
      out += fmt::format("  interval {}\n", num(d.tracers.interval));
    else
      out += "  $ interval: default (tstop / 1000)\n";
    out += "endtracer\n";
  }
  out += "edit\n";
  for (const double t : d.edit.times) out += fmt::format("  times {}\n", num(t));
  out += fmt::format("  restart {}", d.edit.restart_cycles);
  if (d.edit.restart_keep > 0) out += fmt::format(" keep {}", d.edit.restart_keep);
  out += "\nendedit\n";
  return out;
}

}  // namespace ver::hydro
