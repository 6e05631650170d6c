// The rules between the blocks of a deck.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>

#include "driver_stub/hydro/input/deck_blocks.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

namespace {

const EosEntry* find_eos(const Deck& d, int id) {
  for (const auto& e : d.eos)
    if (e.id == id) return &e;
  return nullptr;
}

void check_material(const Deck& d, DeckErrors& errors, int line, const StateSpec& s,
                    std::string_view what) {
  const EosEntry* e = find_eos(d, s.material);
  if (e == nullptr) {
    errors.add(line, "material",
               fmt::format("{}: material {} has no line in the eos block", what, s.material));
    return;
  }
  if (e->kind == EosKind::kVer && (s.pressure || s.energy))
    errors.add(line, s.pressure ? "pressure" : "energy",
               fmt::format("{}: a VER material starts from its density and a temperature (the "
                           "extra variables fix the rest); give temperature or nothing",
                           what));
  if (e->kind == EosKind::kPAlpha && e->palpha.r0 > 0.0 &&
      std::abs(s.density - e->palpha.r0) > 1e-6 * e->palpha.r0)
    errors.add(line, "density",
               fmt::format("{}: density {} differs from the P-alpha material's R0 = {} (its "
                           "initial distension is RHOS / R0)",
                           what, s.density, e->palpha.r0));
}

/// Does the union of the inserts cover [x0, x1]?
bool covers(const Deck& d) {
  std::vector<std::pair<double, double>> spans;
  for (const auto& i : d.inserts) spans.emplace_back(i.x_lo, i.x_hi);
  std::sort(spans.begin(), spans.end());
  double reach = d.mesh.x0;
  for (const auto& [lo, hi] : spans) {
    if (lo > reach) return false;
    reach = std::max(reach, hi);
  }
  return reach >= d.mesh.x1;
}

}  // namespace

void check_deck(Deck& d, DeckErrors& errors, const std::set<std::string>& unclean) {
  const Control& c = d.control;
  // A rule is checked only when every block it reads parsed without an error.
  const auto clean = [&](std::initializer_list<std::string_view> blocks) {
    for (const auto b : blocks)
      if (unclean.count(std::string(b)) > 0) return false;
    return true;
  };
  if (clean({"diatom"}) && d.inserts.empty())
    errors.add(0, "diatom", "no package: the mesh would be empty");
  if (clean({"eos", "epdata"})) {
    for (const auto& ep : d.ep) {
      const EosEntry* e = find_eos(d, ep.id);
      if (e == nullptr) {
        errors.add(ep.line, "matep",
                   fmt::format("material {} has no line in the eos block", ep.id));
        continue;
      }
      if ((ep.kind == EpKind::kVer) != (e->kind == EosKind::kVer))
        errors.add(ep.line, "matep",
                   fmt::format("material {}: a VER matep line goes with a 've' eos line (line {}) "
                               "and the other way round",
                               ep.id, e->line));
      if ((ep.kind == EpKind::kVonMises) != (e->kind == EosKind::kPAlpha))
        errors.add(ep.line, "matep",
                   fmt::format("material {}: a palpha eos line (line {}) takes a VM matep line "
                               "(or none), and VM goes with palpha only",
                               ep.id, e->line));
    }
    for (const auto& e : d.eos) {
      if (e.kind != EosKind::kVer) continue;
      const bool has_ep = std::any_of(d.ep.begin(), d.ep.end(), [&](const EpEntry& ep) {
        return ep.id == e.id && ep.kind == EpKind::kVer;
      });
      if (!has_ep)
        errors.add(
            e.line, "ve",
            fmt::format("material {} needs its 'matep {} VER NAME' line in epdata", e.id, e.id));
    }
  }
  if (clean({"eos", "diatom"}))
    for (const auto& ins : d.inserts)
      check_material(d, errors, ins.line, ins.state, fmt::format("package '{}'", ins.name));
  if (clean({"eos", "boundary"}))
    for (const Boundary* b : {&d.left, &d.right})
      if (b->kind == BoundaryKind::kInflow) {
        check_material(d, errors, b->line, b->inflow, "inflow");
        const EosEntry* e = find_eos(d, b->inflow.material);
        if (e != nullptr && e->kind == EosKind::kPAlpha)
          errors.add(b->line, "inflow",
                     "an inflow of a P-alpha material is not supported (use a host material)");
      }
  if (clean({"control", "mesh", "diatom"}) && c.mode == Mode::kLagrangian && !covers(d))
    errors.add(0, "diatom",
               "in Lagrangian mode the packages must fill the whole mesh [x0, x1] (no void)");
  if (clean({"mesh", "tracer"}))
    for (double x : d.tracers.x)
      if (x < d.mesh.x0 || x > d.mesh.x1)
        errors.add(
            0, "tracer",
            fmt::format("tracer at {} is outside the mesh [{}, {}]", x, d.mesh.x0, d.mesh.x1));
  if (clean({"control", "edit"}))
    for (double t : d.edit.times)
      if (t > c.tstop)
        errors.add(0, "times", fmt::format("edit time {} is after tstop = {}", t, c.tstop));
  std::sort(d.edit.times.begin(), d.edit.times.end());
}

void check_deck(Deck& d) {
  DeckErrors errors{d.file};
  try {
    check_deck(d, errors, {});
  } catch (const DeckErrors::Full&) {
  }
  errors.finish();
}

}  // namespace ver::hydro
