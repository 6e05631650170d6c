// The mock host's deck parser: the report's EOS / EP fragment, every block, and errors that
// name the file, the line and the keyword.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/deck_parser.hpp"
#include "driver_stub/hydro/input/deck_resolved.hpp"

namespace {

using ver::hydro::Deck;
using ver::hydro::DeckError;
using ver::hydro::parse_deck;

const std::string kDeck = R"(* copper flyer on sand
title Copper on sand, 1 km/s
control
  tstop = 2.0e-5  cfl = 0.4
  mode = eulerian
  edit = 5e-6  progress = 50
endcontrol
mesh
  x0 = 0.0 x1 = 6.0 cells = 120
endmesh
eos
mat1 mgrun copper
mat2 ve pmma R0=0.4 T0=0.00121107266 CV=2.65
endeos
epdata
vpdata ../VP_data
matep 1 sg copper
matep 2 VER SAND RHO = 0.4
endepdata
diatom
  package flyer
    material 1
    insert box p1 0.0 p2 2.5 endinsert
    density 8.93  temperature 0.02525  velocity 1.0e5
  endpackage
  package sand
    material 2  x 2.5 6.0  density 0.4
  endpackage
enddiatom
boundary
  left inflow material 1 density 8.93 temperature 0.02525 velocity 1.0e5
  right free
endboundary
tracer
  add 3.0
  add 4.0   $ a second tracer
  interval 1e-7
endtracer
edit
  times 1e-5 1.5e-5
  restart 500
endedit
)";

TEST(HydroDeck, ReportFragmentAndEveryBlock) {
  const Deck d = parse_deck(kDeck, "t.in");
  EXPECT_EQ(d.title, "Copper on sand 1 km/s");
  EXPECT_DOUBLE_EQ(d.control.tstop, 2e-5);
  EXPECT_DOUBLE_EQ(d.control.cfl, 0.4);
  EXPECT_EQ(d.control.mode, ver::hydro::Mode::kEulerian);
  EXPECT_EQ(d.control.progress, 50);
  EXPECT_EQ(d.mesh.cells, 120);
  ASSERT_EQ(d.eos.size(), 2u);
  EXPECT_EQ(d.eos[1].model, "ve");
  EXPECT_EQ(d.eos[1].given, (std::set<std::string>{"r0", "t0", "cv"}));
  ASSERT_EQ(d.ep.size(), 2u);
  EXPECT_EQ(d.ep[1].model, "VER");
  EXPECT_EQ(d.ep[1].kind, d.eos[1].kind);
  EXPECT_EQ(d.ep[1].name, "SAND");
  // the kind's own keys, as the resolved deck writes them back
  const std::string resolved = ver::hydro::resolved_deck(d, "");
  EXPECT_NE(resolved.find("mat2 ve pmma R0 = 0.4 T0 = 0.00121107266 CV = 2.65\n"),
            std::string::npos)
      << resolved;
  EXPECT_NE(resolved.find("matep 2 VER SAND RHO = 0.4  $ the other constants"), std::string::npos)
      << resolved;
  EXPECT_EQ(d.vpdata, "../VP_data");
  ASSERT_EQ(d.inserts.size(), 2u);
  EXPECT_DOUBLE_EQ(d.inserts[0].x_hi, 2.5);
  EXPECT_DOUBLE_EQ(d.inserts[0].state.velocity, 1e5);
  EXPECT_DOUBLE_EQ(*d.inserts[0].state.temperature, 0.02525);
  EXPECT_FALSE(d.inserts[1].state.temperature.has_value());
  EXPECT_EQ(d.left.kind, ver::hydro::BoundaryKind::kInflow);
  EXPECT_DOUBLE_EQ(d.left.inflow.velocity, 1e5);
  EXPECT_EQ(d.right.kind, ver::hydro::BoundaryKind::kFree);
  ASSERT_EQ(d.tracers.x.size(), 2u);
  EXPECT_DOUBLE_EQ(d.tracers.interval, 1e-7);
  ASSERT_EQ(d.edit.times.size(), 2u);
  EXPECT_EQ(d.edit.restart_cycles, 500);
}

/// The message of the DeckError thrown by parsing `text` ("" when none is thrown).
std::string error_of(const std::string& text) {
  try {
    parse_deck(text, "bad.in");
  } catch (const DeckError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(HydroDeck, ErrorsNameFileLineAndKeyword) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"cfl = 0.4", "cfl = 1.5",
       "bad.in:4: keyword 'cfl': 1.5 is outside the allowed range (0, 0.9]"},
      {"cfl = 0.4", "cfl = fast", "bad.in:4: keyword 'cfl': 'fast' is not a finite number"},
      {"cfl = 0.4", "cfll = 0.4", "bad.in:4: keyword 'cfll': unknown in block 'control'"},
      {"mode = eulerian", "mode = ale", "bad.in:5: keyword 'mode': 'ale' is not a mode"},
      {"cells = 120", "cells = 12.5", "bad.in:9: keyword 'cells': 12.5 is not an integer"},
      {"x1 = 6.0", "x1 = -1", "keyword 'x1': x1 = -1 must be greater than x0 = 0"},
      {"T0=0.00121107266", "T0=0.5", "bad.in:13: keyword 've': needs 0 < T0 < R0 < CV"},
      {"CV=2.65", "", "bad.in:13: keyword 've': the ve line needs R0=, T0= and CV="},
      {"mat1 mgrun copper", "mat1 mgrun iron", "bad.in:12: keyword 'mgrun': no built-in table"},
      {"RHO = 0.4", "RHOX = 0.4", "bad.in:18: keyword 'RHOX': unknown in block 'epdata (VER)'"},
      {"matep 2 VER SAND RHO = 0.4", "", "bad.in:13: keyword 've': material 2 needs its"},
      {"material 1\n", "material 7\n", "keyword 'material': package 'flyer': material 7 has no"},
      {"right free", "right open", "bad.in:32: keyword 'right': 'open' is not a boundary kind"},
      {"density 0.4", "density -0.4", "bad.in:27: keyword 'density': -0.4 is outside"},
      {"endmesh", "", "bad.in:11: keyword 'eos': block 'mesh' opened at line 8 is not closed"},
      {"times 1e-5", "times 1e-3", "keyword 'times': edit time 0.001 is after tstop"},
      {"add 3.0", "add 30.0", "keyword 'tracer': tracer at 30 is outside the mesh"},
      {"temperature 0.02525  velocity", "pressure 1e6 velocity", ""},
      {"material 2  x 2.5 6.0  density 0.4", "material 2  x 2.5 6.0  density 0.4 pressure 1",
       "keyword 'pressure': package 'sand': a VER material starts from its density"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(replaced(kDeck, c.from, c.to));
    if (c.expect.empty()) {
      EXPECT_EQ(message, "") << c.from;
    } else {
      EXPECT_NE(message.find(c.expect), std::string::npos)
          << "case '" << c.from << "' -> '" << c.to << "': " << message;
    }
  }
}

TEST(HydroDeck, LagrangianModeNeedsAFullMesh) {
  std::string text = replaced(kDeck, "mode = eulerian", "mode = lagrangian");
  EXPECT_EQ(error_of(text), "");
  text = replaced(text, "x 2.5 6.0", "x 2.5 5.0");
  EXPECT_NE(error_of(text).find("packages must fill the whole mesh"), std::string::npos);
}

TEST(HydroDeck, NeverCrashesOnGarbage) {
  // Every prefix of the deck and a few mangled versions are rejected (or accepted) cleanly.
  int rejected = 0;
  for (std::size_t n = 0; n < kDeck.size(); n += 7) {
    const std::string message = error_of(kDeck.substr(0, n));
    if (!message.empty()) {
      ++rejected;
      EXPECT_EQ(message.rfind("bad.in", 0), 0u) << message;
    }
  }
  EXPECT_GT(rejected, 80);  // all but the prefixes that end after a complete block
  EXPECT_NE(error_of(std::string("control\n\x01\xff=\n")).find("bad.in"), std::string::npos);
  EXPECT_NE(error_of("").find("required block is missing"), std::string::npos);
}

TEST(HydroDeck, MissingFileIsAnError) {
  try {
    ver::hydro::read_deck("/nonexistent/deck.in");
    FAIL();
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/deck.in: cannot open"), std::string::npos);
  }
}

}  // namespace
