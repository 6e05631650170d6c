#include "driver_stub/hydro2d/output/timing2d.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace ver::hydro2d {

namespace {

nlohmann::ordered_json part(const hydro::WallClock& c) {
  nlohmann::ordered_json j;
  j["calls"] = c.calls;
  j["cells"] = c.cells;
  j["wall_seconds"] = c.seconds;
  j["cpu_seconds"] = c.cpu_seconds;
  j["ns_per_cell"] = c.ns_per_cell();
  return j;
}

}  // namespace

void write_timing2d(const std::filesystem::path& path, const Host2d& h, double wall_seconds) {
  nlohmann::ordered_json j;
  j["threads"] = h.pool ? h.pool->threads() : 1;
  j["cells"] = h.state.mesh.cells();
  j["cycles"] = h.state.cycle;
  j["wall_seconds"] = wall_seconds;
  const double updates =
      static_cast<double>(h.state.mesh.cells()) * static_cast<double>(h.state.cycle);
  j["cell_updates_per_second"] = wall_seconds > 0.0 ? updates / wall_seconds : 0.0;
  j["mode"] = h.setup.control.eulerian ? "eulerian" : "lagrangian";
  if (h.setup.control.eulerian)  // the traces the remap discarded (Control2d::mf_min)
    j["discards"] = h.remap_totals.discards;
  j["parts"] = {{"timestep", part(h.clocks.timestep)},
                {"lagrange", part(h.clocks.lagrange)},
                {"remap", part(h.clocks.remap)},
                {"thermo", part(h.clocks.thermo)}};
  double cycle = 0.0;  // the parts' sum: the cycle, the materials' calls in it
  for (const hydro::WallClock* c :
       {&h.clocks.timestep, &h.clocks.lagrange, &h.clocks.remap, &h.clocks.thermo})
    cycle += c->seconds;
  double materials = 0.0;
  nlohmann::ordered_json mats = nlohmann::ordered_json::array();
  for (int k = 0; k < h.nmat(); ++k) {
    const hydro::Material& m = h.materials[k];
    nlohmann::ordered_json mj;
    mj["name"] = m.name;
    mj["kind"] = std::string(m.model->kind());
    if (const hydro::HookClocks* hooks = m.model->hook_clocks(); hooks != nullptr) {
      const hydro::HookClocks& c = *hooks;  // the VER hooks (EOSVES: the set-up's, not a cycle's)
      mj["VERDRV"] = part(c.verdrv);
      mj["VERSWP"] = part(c.verswp);
      mj["EOSVEV"] = part(c.eosvev);
      mj["VERSTO"] = part(c.versto);
      materials += c.verdrv.seconds + c.verswp.seconds + c.eosvev.seconds + c.versto.seconds;
    } else {
      mj["eos"] = part(h.clocks.materials.eos[k]);
      mj["strength"] = part(h.clocks.materials.strength[k]);
      materials += h.clocks.materials.eos[k].seconds + h.clocks.materials.strength[k].seconds;
    }
    mats.push_back(mj);
  }
  j["materials"] = mats;
  const auto per_cell = [&](double seconds) {
    return updates > 0.0 ? 1e9 * seconds / updates : 0.0;
  };
  // the host's cost per cell and cycle, split: its own work (the parts less the materials'
  // calls), of which the remap's, and the materials'
  j["ns_per_cell_cycle"] = {{"cycle", per_cell(cycle)},
                            {"host", per_cell(cycle - materials)},
                            {"remap", per_cell(h.clocks.remap.seconds)},
                            {"materials", per_cell(materials)}};
  std::ofstream file(path);
  file << j.dump(2) << '\n';
  file.close();
  if (!file) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
}

}  // namespace ver::hydro2d
