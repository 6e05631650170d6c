// The 2D deck (driver_stub/hydro2d/input/deck2d.hpp, docs/host2d.md section 10): a deck with a
// 2D mesh block, sides, an inflow, box and disk packages and the 1D host's materials is read and
// set up; a deck with many errors reports every one in one pass with file, line and key; a run
// writes its VTK series, run.pvd, the cells CSVs, the deck's tracer, summary.json (with the
// provenance) and timing.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro2d/cycle/host2d.hpp"
#include "driver_stub/hydro2d/input/deck2d.hpp"
#include "driver_stub/hydro2d/output/restart2d.hpp"
#include "driver_stub/hydro2d/run/run2d.hpp"
#include "tests/test_hydro2d_support.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro2d::Boundary2d;

const std::string kDeck = R"(
title Copper into sand around a gas bubble, rz
control
  tstop = 2.0e-7  cfl = 0.5  mode = lagrangian  edit = 1.0e-7
endcontrol
mesh
  geometry = rz  r1 = 0.2  z1 = 0.4  nr = 4  nz = 8
  rhigh = wall  zhigh = free
  zlow = inflow material 1 density 8.93 velocity 1.0e5
endmesh
)" + ver::test2d::copper_sand_blocks("  mat3 ideal air GAMMA = 1.4\n") +
                          R"(diatom
  package flyer
    material 1  box 0.0 0.2 0.0 0.1  density 8.93  velocity 0.0 1.0e5
  endpackage
  package sand
    material 2  box 0.0 0.2 0.1 0.4  density 0.4
  endpackage
  package bubble
    material 3  disk 0.0 0.3 0.06  density 0.00129  pressure 1.0e6
  endpackage
enddiatom
tracer
  add 0.05 0.25  interval 5.0e-8
endtracer
)";

TEST(Hydro2dDeck, ReadsTheMeshSidesPackagesAndMaterials) {
  EXPECT_TRUE(ver::hydro2d::is_deck2d(kDeck));
  EXPECT_FALSE(ver::hydro2d::is_deck2d(ver::test::copper_on_sand_deck({})));
  const auto d = ver::hydro2d::parse_deck2d(kDeck, "rz.in");
  const auto& s = d.setup;
  EXPECT_EQ(s.geometry, ver::hydro2d::Geometry::kAxisymmetric);
  EXPECT_EQ(s.nr, 4);
  EXPECT_EQ(s.nz, 8);
  EXPECT_EQ(s.sides[0], Boundary2d::kAxis);  // defaulted: rz with r0 = 0
  EXPECT_EQ(s.sides[1], Boundary2d::kWall);
  EXPECT_EQ(s.sides[2], Boundary2d::kInflow);
  EXPECT_EQ(s.sides[3], Boundary2d::kFree);
  EXPECT_DOUBLE_EQ(s.inflow[2].speed, 1.0e5);
  ASSERT_EQ(s.regions.size(), 3u);
  EXPECT_EQ(s.regions[2].shape, ver::hydro2d::Shape2d::kDisk);
  EXPECT_DOUBLE_EQ(s.regions[0].uz, 1.0e5);
  EXPECT_DOUBLE_EQ(s.control.q_quad, 1.0);  // the 2D default when the deck gives none
  EXPECT_TRUE(s.control.limiter);
  EXPECT_FALSE(s.control.area_weighted);  // the control-volume forces unless the deck asks
  const auto setup = ver::hydro2d::setup_of(d, ver::test::kVpFile);
  ASSERT_EQ(setup.materials.size(), 3u);
  EXPECT_EQ(setup.regions[2].material, 2);
  EXPECT_EQ(setup.inflow[2].material, 0);
  const auto h = ver::hydro2d::make_host2d(setup);
  EXPECT_EQ(h.materials[1].model->kind(), "VER hooks");
  // the bubble's cells (centres within 0.06 of (0, 0.3)) are air, the rest of the row sand
  const auto& m = h.state.mesh;
  EXPECT_TRUE(h.state.mats[2].present(m.cell(0, 5)));
  EXPECT_TRUE(h.state.mats[1].present(m.cell(3, 5)));
  EXPECT_GT(h.work.z_side[2], 0.0);  // the inflow's impedance
}

TEST(Hydro2dDeck, DvmaxReachesTheTimeStepAndDefaultsToTheTwoDimensionalLimit) {
  EXPECT_DOUBLE_EQ(ver::hydro2d::parse_deck2d(kDeck, "rz.in").setup.control.dv_max, 0.1);
  std::string deck = kDeck;
  const std::string control = "mode = lagrangian";
  deck.replace(deck.find(control), control.size(), control + "  dvmax = 0.05");
  EXPECT_DOUBLE_EQ(ver::hydro2d::parse_deck2d(deck, "rz.in").setup.control.dv_max, 0.05);
}

TEST(Hydro2dDeck, MfminIsReadCheckedAndInTheSetUpHashOnlyWhenGiven) {
  const auto plain = ver::hydro2d::parse_deck2d(kDeck, "rz.in").setup;
  EXPECT_EQ(plain.control.mf_min, 0.0);
  const auto with = [](const std::string& words) {
    std::string deck = kDeck;  // at the end of the control line
    const std::string control = "edit = 1.0e-7";
    deck.replace(deck.find(control), control.size(), control + "  " + words);
    return deck;
  };
  const auto set = ver::hydro2d::parse_deck2d(with("mfmin = 1e-9"), "rz.in").setup;
  EXPECT_EQ(set.control.mf_min, 1e-9);
  EXPECT_EQ(set.control.cfl, plain.control.cfl);  // the rest of the line is still read
  // 0 (the default) is not hashed: the dumps of the set-ups without it stay valid
  auto zero = plain;
  zero.control.mf_min = 0.0;
  EXPECT_EQ(ver::hydro2d::setup_hash2d(zero), ver::hydro2d::setup_hash2d(plain));
  EXPECT_NE(ver::hydro2d::setup_hash2d(set), ver::hydro2d::setup_hash2d(plain));
  for (const auto& [words, want] : std::vector<std::pair<std::string, std::string>>{
           {"mfmin = 2e-3", "rz.in:4: keyword 'mfmin': 2e-3 is outside the allowed range"},
           {"mfmin = -1e-9", "rz.in:4: keyword 'mfmin': -1e-9 is outside the allowed range"},
           {"mfmin = tiny", "rz.in:4: keyword 'mfmin': 'tiny' is not a finite number"},
           {"mfmin", "rz.in:4: keyword 'mfmin': a value is missing"},
           {"mfmin = 1e-9  mfmin = 1e-8", "rz.in:4: keyword 'mfmin': given twice"}}) {
    try {
      ver::hydro2d::parse_deck2d(with(words), "rz.in");
      ADD_FAILURE() << "no error for " << words;
    } catch (const ver::hydro::DeckError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
}

TEST(Hydro2dDeck, ShippedDecksReadAndSetUp) {
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(VER_DATA_DIR "/decks2d")) {
    if (entry.path().extension() != ".in") continue;
    ++decks;
    const auto d = ver::hydro2d::read_deck2d(entry.path());
    EXPECT_NO_THROW(ver::hydro2d::make_host2d(ver::hydro2d::setup_of(d, ver::test::kVpFile)))
        << entry.path();
  }
  EXPECT_GE(decks, 3);
}

// The 2D switches of the control block: the area-weighted forces and the limiter, each read
// wherever it stands on its line; the rest of the line stays the 1D host's.
TEST(Hydro2dDeck, ControlSwitchesAreRead) {
  std::string deck = kDeck;
  const std::string old = "mode = lagrangian";
  deck.replace(deck.find(old), old.size(), "areaforces = on  mode = lagrangian  limiter = off");
  const auto s = ver::hydro2d::parse_deck2d(deck, "rz.in").setup;
  EXPECT_TRUE(s.control.area_weighted);
  EXPECT_FALSE(s.control.limiter);
  EXPECT_DOUBLE_EQ(s.control.cfl, 0.5);
  deck.replace(deck.find("areaforces = on"), 15, "areaforces = 1");
  try {
    ver::hydro2d::parse_deck2d(deck, "rz.in");
    FAIL() << "no error";
  } catch (const ver::hydro::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("rz.in:4: keyword 'areaforces': '1' is not a switch"),
              std::string::npos)
        << e.what();
  }
}

TEST(Hydro2dDeck, EveryErrorInOnePassWithFileLineAndKey) {
  const std::string bad = R"(control
  tstop = 1e-6  mode = eulerian  limiter = maybe
endcontrol
mesh
  geometry = spherical  r1 = 1  z1 = 1  nr = 0  nz = 4
  zhigh = axis
endmesh
eos
  mat1 ideal air
endeos
diatom
  package a
    material 1  box 0 1 0 1  density 1.0  colour red
  endpackage
  package b
    material 5  disk 0 0.5 -1  density 1.0
  endpackage
enddiatom
boundary
  left free
endboundary
)";
  try {
    ver::hydro2d::parse_deck2d(bad, "bad.in");
    FAIL() << "no error";
  } catch (const ver::hydro::DeckError& e) {
    const std::string m = e.what();
    for (const char* want :
         {"bad.in:2: keyword 'limiter': 'maybe' is not a switch",
          "bad.in:5: keyword 'geometry': 'spherical' is not a geometry", "bad.in:5: keyword 'nr'",
          "bad.in:6: keyword 'zhigh'", "bad.in:13: keyword 'colour'", "bad.in:16: keyword 'disk'",
          "bad.in:19: keyword 'boundary'"})
      EXPECT_NE(m.find(want), std::string::npos) << want << "\n in:\n" << m;
  }
  // the cross-block rules once the blocks are clean: a missing material, a hole (void) in
  // Lagrangian mode
  const std::string rules = R"(control
  tstop = 1e-6  mode = lagrangian
endcontrol
mesh
  geometry = planar  r1 = 1  z1 = 1  nr = 4  nz = 4
endmesh
eos
  mat1 ideal air
endeos
diatom
  package a
    material 1  box 0 1 0 0.5  density 1.0
  endpackage
  package b
    material 5  box 0 0.5 0.5 1  density 1.0
  endpackage
enddiatom
)";
  try {
    ver::hydro2d::parse_deck2d(rules, "rules.in");
    FAIL() << "no error";
  } catch (const ver::hydro::DeckError& e) {
    const std::string m = e.what();
    for (const char* want :
         {"rules.in:14: keyword 'material': package 'b': material 5",
          "keyword 'diatom': in Lagrangian mode the packages must fill the mesh"})
      EXPECT_NE(m.find(want), std::string::npos) << want << "\n in:\n" << m;
  }
}

TEST(Hydro2dDeck, ARunWritesTheVtkSeriesTheSummaryAndTheTiming) {
  const auto d = ver::hydro2d::parse_deck2d(kDeck, "rz.in");
  auto h = ver::hydro2d::make_host2d(ver::hydro2d::setup_of(d, ver::test::kVpFile));
  ver::hydro2d::Run2dOptions o;
  o.out_dir = ver::test::fresh_dir("hydro2d_deck_", "run");
  o.log = nullptr;
  o.provenance.version = "test";
  o.provenance.vp_data = ver::test::kVpFile;
  const auto out = ver::hydro2d::run_deck2d(d, h, o);
  ASSERT_TRUE(out.completed) << out.message;
  namespace fs = std::filesystem;
  for (const char* f : {"run_0000.vtr", "run_0001.vts", "run_0002.vts", "run.pvd", "cells_0000.csv",
                        "cells_0002.csv", "tracer_01.csv", "summary.json", "timing.json"})
    EXPECT_TRUE(fs::exists(o.out_dir / f)) << f;
  const auto j = nlohmann::json::parse(ver::test::slurp(o.out_dir / "summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["host"], "2d");
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 2.0e-7);
  EXPECT_EQ(j["provenance"]["version"], "test");
  ASSERT_EQ(j["provenance"]["vp_rows"].size(), 1u);  // the sand's row SAND
  EXPECT_EQ(j["provenance"]["vp_rows"][0]["name"], "SAND");
  EXPECT_LT(std::abs(j["energy"]["relative_error"].get<double>()), 1e-12);
  EXPECT_GT(j["hook_calls"].get<long>(), 0);
  EXPECT_EQ(j["vtk"].size(), 3u);
  ASSERT_EQ(j["tracers"].size(), 1u);
  EXPECT_EQ(j["tracers"][0]["z0"], 0.25);
  const auto timing = nlohmann::json::parse(ver::test::slurp(o.out_dir / "timing.json"));
  for (const char* part : {"timestep", "lagrange", "remap", "thermo"})
    EXPECT_TRUE(timing["parts"].contains(part)) << part;
  EXPECT_EQ(timing["parts"]["remap"]["calls"], 0);  // Lagrangian: no remap
  EXPECT_GE(timing["parts"]["lagrange"]["calls"].get<long>(), j["cycles"].get<long>());
  EXPECT_EQ(timing["materials"].size(), 3u);
  const std::string vtk = ver::test::slurp(o.out_dir / "run_0002.vts");
  for (const char* field : {"Name=\"s_copper\"", "Name=\"s_sand\"", "Name=\"vf_air\""})
    EXPECT_NE(vtk.find(field), std::string::npos) << field;
  // a second run into the same folder is refused (the 1D host's run-folder rule)
  auto again = ver::hydro2d::make_host2d(ver::hydro2d::setup_of(d, ver::test::kVpFile));
  EXPECT_THROW(ver::hydro2d::run_deck2d(d, again, o), std::runtime_error);
}

}  // namespace
