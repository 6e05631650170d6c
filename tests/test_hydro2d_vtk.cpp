// The 2D host's VTK output read back by the real VTK reader (/usr/bin/python3 with
// python3-vtk9, tests/hydro2d_vtk_check.py): a Lagrangian run of two gases writes a .vtr at
// t = 0 (nodes on the fixed mesh) and a .vts after it moved, with their .pvd; the script
// compares file types, sizes, field names and the values at a probe cell with the host's own
// values, which this test writes to a JSON file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "driver_stub/hydro2d/output/timing2d.hpp"
#include "driver_stub/hydro2d/output/vtk_writer.hpp"
#include "tests/test_hydro2d_support.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro2d::Boundary2d;
using ver::hydro2d::Geometry;
namespace t2 = ver::test2d;

nlohmann::ordered_json expected(const ver::hydro2d::Host2d& h,
                                const std::vector<ver::hydro2d::CellField>& fields,
                                const std::filesystem::path& file, int probe, int probe_node) {
  nlohmann::ordered_json j;
  j["file"] = file.filename().string();
  j["time"] = h.state.t;
  j["cells"] = h.state.mesh.cells();
  j["points"] = h.state.mesh.nodes();
  j["probe"] = probe;
  j["probe_node"] = probe_node;
  j["node_position"] = {h.state.r[probe_node], h.state.z[probe_node]};
  nlohmann::ordered_json f;
  for (const auto& field : fields) {
    std::vector<double> v(field.values.begin() + field.components * probe,
                          field.values.begin() + field.components * (probe + 1));
    f[field.name] = v;
  }
  j["fields"] = f;
  return j;
}

TEST(Hydro2dVtk, TheRealReaderReadsTheHostsValues) {
  auto s = t2::gas_setup(Geometry::kAxisymmetric, 8, 6, 1.0, 1.0, 1.4, 1.0);
  s.materials[0].name = "air";
  ver::hydro2d::Gas2d helium;
  helium.name = "helium";
  helium.gamma = 5.0 / 3.0;
  helium.cv = 3.0;
  s.materials.push_back(helium);
  ver::hydro2d::Region2d hot = s.regions[0];
  hot.material = 1;
  hot.r_hi = 0.5;
  hot.z_hi = 0.5;
  hot.p = 8.0;
  s.regions.push_back(hot);
  s.sides = {Boundary2d::kAxis, Boundary2d::kFree, Boundary2d::kWall, Boundary2d::kTransmissive};
  auto h = ver::hydro2d::make_host2d(s);
  const auto dir = ver::test::fresh_dir("hydro2d_vtk_", "run");
  std::filesystem::create_directories(dir);
  const int probe = h.state.mesh.cell(3, 2), probe_node = h.state.mesh.node(4, 3);
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  std::vector<ver::hydro2d::PvdEntry> entries;
  for (int step = 0; step < 2; ++step) {
    if (step == 1) ver::hydro2d::advance2d(h, 0.1);
    const auto fields = ver::hydro2d::cell_fields(h);
    const auto path = ver::hydro2d::write_vtk(h, fields, dir / fmt::format("run_{:04d}", step));
    EXPECT_EQ(path.extension(), step == 0 ? ".vtr" : ".vts");
    entries.push_back({h.state.t, path.filename().string()});
    files.push_back(expected(h, fields, path, probe, probe_node));
  }
  EXPECT_GT(h.state.mats[1].p[probe], 0.0);  // the probe is helium, next to air
  ver::hydro2d::write_pvd(dir / "run.pvd", entries);
  std::ofstream(dir / "expected.json") << nlohmann::ordered_json{{"files", files}}.dump(1);
  const std::string cmd =
      fmt::format("/usr/bin/python3 {}/tests/hydro2d_vtk_check.py {} {} 2>&1", VER_SOURCE_DIR,
                  (dir / "run.pvd").string(), (dir / "expected.json").string());
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("run_0001.vts: 17 fields, 48 cells agree"), std::string::npos) << out;
}

TEST(Hydro2dVtk, AnUnwritableFileIsNamed) {
  auto h = ver::hydro2d::make_host2d(t2::gas_setup(Geometry::kPlanar, 2, 2, 1.0, 1.0, 1.4, 1.0));
  try {
    ver::hydro2d::write_vtk(h, ver::hydro2d::cell_fields(h), "/nonexistent/dir/run");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/run.vtr"), std::string::npos);
  }
}

TEST(Hydro2dVtk, TimingJsonCountsTheCyclesParts) {
  auto h = ver::hydro2d::make_host2d(t2::gas_setup(Geometry::kPlanar, 6, 4, 1.0, 1.0, 1.4, 1.0));
  h.state.ur[h.state.mesh.node(3, 2)] = 0.5;  // something to move
  ver::hydro2d::advance2d(h, 0.05);
  const auto dir = ver::test::fresh_dir("hydro2d_timing_", "run");
  std::filesystem::create_directories(dir);
  ver::hydro2d::write_timing2d(dir / "timing.json", h, 0.25);
  std::ifstream in(dir / "timing.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["threads"], 1);
  EXPECT_EQ(j["cells"], 24);
  EXPECT_EQ(j["cycles"], h.state.cycle);
  EXPECT_DOUBLE_EQ(j["cell_updates_per_second"].get<double>(),
                   24.0 * static_cast<double>(h.state.cycle) / 0.25);
  for (const char* part : {"timestep", "lagrange", "thermo"}) {
    EXPECT_EQ(j["parts"][part]["calls"], h.state.cycle) << part;  // no step was repeated
    EXPECT_EQ(j["parts"][part]["cells"], 24 * h.state.cycle) << part;
    EXPECT_GE(j["parts"][part]["wall_seconds"].get<double>(), 0.0) << part;
  }
}

}  // namespace
