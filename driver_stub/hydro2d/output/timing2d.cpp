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
  j["parts"] = {{"timestep", part(h.clocks.timestep)},
                {"lagrange", part(h.clocks.lagrange)},
                {"thermo", part(h.clocks.thermo)}};
  std::ofstream file(path);
  file << j.dump(2) << '\n';
  file.close();
  if (!file) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
}

}  // namespace ver::hydro2d
