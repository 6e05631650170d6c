// The rules between the blocks of a deck.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>

#include "driver_stub/hydro/input/deck_blocks.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/materials/material_kind.hpp"

namespace ver::hydro {

namespace {

const EosEntry* find_eos(const Deck& d, int id) {
  for (const auto& e : d.eos)
    if (e.id == id) return &e;
  return nullptr;
}

void check_material(const Deck& d, DeckErrors& errors, int line, const StateSpec& s,
                    std::string_view what, bool inflow) {
  const EosEntry* e = find_eos(d, s.material);
  if (e == nullptr) {
    errors.add(line, "material",
               fmt::format("{}: material {} has no line in the eos block", what, s.material));
    return;
  }
  try {
    e->kind->check_state(d, *e, line, s, what, inflow);  // the kind's own rules
  } catch (const DeckError& error) {
    errors.add(error.what());
  }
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

/// "; the mgrun eos line takes a sg matep line or none" (the kind's strength words).
std::string ep_rule(const MaterialKind& k) {
  const auto words = k.ep_models();
  if (words.empty()) return "; that eos model takes no matep line";
  return fmt::format("; the {} eos line takes a {} matep line{}", k.eos_models().front(),
                     words.front(), k.needs_ep() ? "" : " or none");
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
      if (ep.kind != e->kind)
        errors.add(ep.line, "matep",
                   fmt::format("material {}: a {} matep line goes with a {} eos line, not with "
                               "its {} eos line (line {}){}",
                               ep.id, ep.model, ep.kind->eos_models().front(), e->model, e->line,
                               ep_rule(*e->kind)));
    }
    for (const auto& e : d.eos) {
      if (!e.kind->needs_ep()) continue;
      const bool has_ep =
          std::any_of(d.ep.begin(), d.ep.end(), [&](const EpEntry& ep) { return ep.id == e.id; });
      if (!has_ep)
        errors.add(e.line, e.model,
                   fmt::format("material {} needs its 'matep {} {} NAME' line in epdata", e.id,
                               e.id, e.kind->ep_models().front()));
    }
  }
  if (clean({"eos", "diatom"}))
    for (const auto& ins : d.inserts)
      check_material(d, errors, ins.line, ins.state, fmt::format("package '{}'", ins.name), false);
  if (clean({"eos", "boundary"}))
    for (const Boundary* b : {&d.left, &d.right})
      if (b->kind == BoundaryKind::kInflow)
        check_material(d, errors, b->line, b->inflow, "inflow", true);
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
