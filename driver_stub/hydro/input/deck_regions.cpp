// The `diatom` (material inserts) and `boundary` blocks, and the state keys they share.
#include <fmt/format.h>

#include <array>
#include <initializer_list>
#include <set>
#include <string>

#include "driver_stub/hydro/input/deck_blocks.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"

namespace ver::hydro {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::string_view kStateKeys =
    "material, density (g/cm3), temperature (eV), pressure (dyn/cm2), energy (erg/g), velocity "
    "(cm/s)";

void read_box(Cursor& in, const Token& insert, Insert& ins) {
  const Token& shape = in.word(insert);
  if (shape.lower != "box")
    deck_fail(in.file(), shape.line, insert.text,
              fmt::format("'{}' is not a 1D shape (allowed: box)", shape.text));
  bool p1 = false, p2 = false;
  while (true) {
    const Token& key = in.word(insert);
    if (key.lower == "endinsert") break;
    if (key.lower == "p1") {
      ins.x_lo = in.number(key, {-kInf, kInf, true, true});
      p1 = true;
    } else if (key.lower == "p2") {
      ins.x_hi = in.number(key, {-kInf, kInf, true, true});
      p2 = true;
    } else {
      in.unknown(key, "insert box", "p1 X, p2 X, endinsert");
    }
  }
  if (!p1 || !p2) deck_fail(in.file(), insert.line, insert.text, "insert box needs p1 and p2");
}

/// The state's required keys (not given at all: a key given with a bad value is reported
/// already) and its one thermal key.
void check_state(const Cursor& in, int line, std::string_view what, const StateSpec& s,
                 const std::set<std::string>& given) {
  if (s.material == 0 && given.count("material") == 0)
    in.report(line, "material", fmt::format("required in {}", what));
  if (!(s.density > 0.0) && given.count("density") == 0)
    in.report(line, "density", fmt::format("required in {}", what));
  const int n =
      int{s.temperature.has_value()} + int{s.pressure.has_value()} + int{s.energy.has_value()};
  if (n > 1)
    in.report(line, "temperature",
              fmt::format("give at most one of temperature, pressure, energy in {}", what));
}

constexpr std::array<std::string_view, 9> kPackageKeys{"x",       "insert",      "material",
                                                       "density", "temperature", "pressure",
                                                       "energy",  "velocity",    "endpackage"};
constexpr std::array<std::string_view, 6> kInflowKeys{"material", "density", "temperature",
                                                      "pressure", "energy",  "velocity"};

}  // namespace

bool parse_state_key(Cursor& in, const Token& key, StateSpec& s) {
  const std::string& k = key.lower;
  if (k == "material") {
    s.material = static_cast<int>(in.integer(key, 1, 99));
  } else if (k == "density") {
    s.density = in.number(key, {0.0, kInf, true, true});
  } else if (k == "temperature") {
    s.temperature = in.number(key, {0.0, kInf, true, true});
  } else if (k == "pressure") {
    s.pressure = in.number(key, {-kInf, kInf, true, true});
  } else if (k == "energy") {
    s.energy = in.number(key, {-kInf, kInf, true, true});
  } else if (k == "velocity") {
    s.velocity = in.number(key, {-kInf, kInf, true, true});
  } else {
    return false;
  }
  return true;
}

void parse_diatom(std::string_view file, const Block& block, Deck& deck) {
  Cursor in = Cursor::of_block(file, block);
  in.each_key({"package"}, [&](const Token& open) {
    if (open.lower != "package") in.unknown(open, "diatom", "package NAME ... endpackage");
    Insert ins;
    ins.name = in.word(open).text;
    ins.line = open.line;
    bool region = false;
    std::set<std::string> seen;
    const std::size_t before = in.errors();
    while (true) {
      if (in.done())
        deck_fail(file, open.line, open.text,
                  fmt::format("package '{}' is not closed by endpackage", ins.name));
      const Token& key = in.next();
      if (key.lower == "endpackage") break;
      in.guard(key, kPackageKeys, [&] {
        in.once(key, seen, fmt::format("package '{}'", ins.name), key.lower == "insert" ? "x" : "");
        if (key.lower == "x") {
          ins.x_lo = in.number(key, {-kInf, kInf, true, true});
          ins.x_hi = in.number(key, {-kInf, kInf, true, true});
          region = true;
        } else if (key.lower == "insert") {
          read_box(in, key, ins);
          region = true;
        } else if (!parse_state_key(in, key, ins.state)) {
          in.unknown(key, "package",
                     fmt::format("x LO HI, insert box p1 LO p2 HI endinsert, {}", kStateKeys));
        }
      });
    }
    if (!region && seen.count("x") == 0)
      in.report(open.line, open.text,
                fmt::format("package '{}' needs its region (x LO HI)", ins.name));
    if (region && in.errors() == before && !(ins.x_hi > ins.x_lo))
      in.report(open.line, "x",
                fmt::format("package '{}': the upper end {} must exceed the lower end {}", ins.name,
                            ins.x_hi, ins.x_lo));
    check_state(in, open.line, fmt::format("package '{}'", ins.name), ins.state, seen);
    deck.inserts.push_back(std::move(ins));
  });
}

void parse_boundary(std::string_view file, const Block& block, Deck& deck) {
  each_line(block, [&](const DeckLine& line) {
    Cursor in = Cursor::of_line(file, line, block.errors);
    const Token& side = in.next();
    Boundary* b = nullptr;
    if (side.lower == "left" || side.lower == "xlo") {
      b = &deck.left;
    } else if (side.lower == "right" || side.lower == "xhi") {
      b = &deck.right;
    } else {
      in.unknown(side, "boundary", "left KIND ..., right KIND ...");
    }
    if (b->line != 0)
      deck_fail(file, line.number, side.text,
                fmt::format("this side is already set at line {}", b->line));
    b->line = line.number;
    const Token& kind = in.word(side);
    if (kind.lower == "free") {
      b->kind = BoundaryKind::kFree;
    } else if (kind.lower == "wall") {
      b->kind = BoundaryKind::kWall;
    } else if (kind.lower == "transmissive") {
      b->kind = BoundaryKind::kTransmissive;
    } else if (kind.lower == "inflow") {
      b->kind = BoundaryKind::kInflow;
    } else {
      deck_fail(file, kind.line, side.text,
                fmt::format("'{}' is not a boundary kind (allowed: free, wall, inflow, "
                            "transmissive)",
                            kind.text));
    }
    if (b->kind != BoundaryKind::kInflow && !in.done())
      deck_fail(file, in.peek().line, in.peek().text,
                fmt::format("only an inflow boundary takes a state ('{}' after '{}')",
                            in.peek().text, kind.text));
    std::set<std::string> seen;
    in.each_key(kInflowKeys, [&](const Token& key) {
      in.once(key, seen, "this boundary line");
      if (!parse_state_key(in, key, b->inflow)) in.unknown(key, "boundary (inflow)", kStateKeys);
    });
    if (b->kind == BoundaryKind::kInflow)
      check_state(in, line.number, "the inflow state", b->inflow, seen);
  });
}

}  // namespace ver::hydro
