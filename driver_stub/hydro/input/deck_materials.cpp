// The `eos ... endeos` and `epdata ... endepdata` blocks.
#include <fmt/format.h>

#include <cctype>
#include <set>
#include <string>

#include "driver_stub/hydro/input/deck_blocks.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/ui_keys.hpp"

namespace ver::hydro {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Range kPositive{0.0, kInf, true, true};

/// "mat2" -> 2; also "mat 2" (the number as the next word).
int material_number(Cursor& in, std::string_view file, const Token& first) {
  std::string_view digits = std::string_view(first.lower).substr(3);
  if (digits.empty()) return static_cast<int>(in.integer(first, 1, 99));
  for (const char ch : digits)
    if (std::isdigit(static_cast<unsigned char>(ch)) == 0)
      deck_fail(file, first.line, first.text, "expected mat<N> with N in [1, 99]");
  const auto n = parse_number(digits);
  if (!n || *n < 1 || *n > 99)
    deck_fail(file, first.line, first.text, "the material number must be in [1, 99]");
  return static_cast<int>(*n);
}

void parse_mgrun(Cursor& in, MieGruneisenParams& mg, std::set<std::string>& given) {
  in.each_key({"r0", "cs", "s1", "g0", "cv", "t0"}, [&](const Token& key) {
    in.once(key, given, "this line");
    if (key.lower == "r0") {
      mg.rho0 = in.number(key, kPositive);
    } else if (key.lower == "cs") {
      mg.c0 = in.number(key, kPositive);
    } else if (key.lower == "s1") {
      mg.s = in.number(key, {0.0, 5.0});
    } else if (key.lower == "g0") {
      mg.gamma0 = in.number(key, {0.0, 10.0});
    } else if (key.lower == "cv") {
      mg.cv = in.number(key, kPositive);
    } else if (key.lower == "t0") {
      mg.t0 = in.number(key, kPositive);
    } else {
      in.unknown(key, "eos (mgrun)", "R0 (g/cm3), CS (cm/s), S1, G0, CV (erg/(g eV)), T0 (eV)");
    }
  });
}

void parse_ideal(Cursor& in, IdealGasParams& gas, std::set<std::string>& given) {
  in.each_key({"gamma", "cv"}, [&](const Token& key) {
    in.once(key, given, "this line");
    if (key.lower == "gamma") {
      gas.gamma = in.number(key, {1.0, 5.0, true, false});
    } else if (key.lower == "cv") {
      gas.cv = in.number(key, kPositive);
    } else {
      in.unknown(key, "eos (ideal)", "GAMMA, CV (erg/(g eV))");
    }
  });
}

void parse_ve(Cursor& in, std::string_view file, const Token& model, VeParams& ve,
              std::set<std::string>& given) {
  const std::size_t before = in.errors();
  in.each_key({"r0", "t0", "cv"}, [&](const Token& key) {
    in.once(key, given, "this line");
    if (key.lower == "r0") {
      ve.r0 = in.number(key, kPositive);
    } else if (key.lower == "t0") {
      ve.t0 = in.number(key, kPositive);
    } else if (key.lower == "cv") {
      ve.cv = in.number(key, kPositive);
    } else {
      in.unknown(key, "eos (ve)",
                 "R0 (rho0), T0 (the gas density rho0g, not a temperature), CV (rho0s), g/cm3");
    }
  });
  if (given.count("r0") == 0 || given.count("t0") == 0 || given.count("cv") == 0)
    deck_fail(file, model.line, model.text, "the ve line needs R0=, T0= and CV=");
  if (in.errors() == before && !(ve.t0 < ve.r0 && ve.r0 < ve.cv))
    deck_fail(file, model.line, model.text,
              fmt::format("needs 0 < T0 < R0 < CV (gas < porous < solid density); got T0 = {}, "
                          "R0 = {}, CV = {}",
                          ve.t0, ve.r0, ve.cv));
}

/// mat<N> palpha ROW [R0= PE= PS= N= CE=]; PE, PS, CE required.
void parse_palpha(Cursor& in, std::string_view file, const Token& model, PAlphaParams& pa,
                  std::set<std::string>& given) {
  const std::size_t before = in.errors();
  in.each_key({"r0", "pe", "ps", "n", "ce"}, [&](const Token& key) {
    in.once(key, given, "this line");
    if (key.lower == "r0") {
      pa.r0 = in.number(key, kPositive);
    } else if (key.lower == "pe") {
      pa.pe = in.number(key, kPositive);
    } else if (key.lower == "ps") {
      pa.ps = in.number(key, kPositive);
    } else if (key.lower == "n") {
      pa.n = in.number(key, {0.0, 10.0, true, false});
    } else if (key.lower == "ce") {
      pa.ce = in.number(key, kPositive);
    } else {
      in.unknown(key, "eos (palpha)",
                 "R0 (g/cm3), PE, PS (dyn/cm2), N, CE (cm/s); the solid is the VP_data row named "
                 "after 'palpha'");
    }
  });
  if (given.count("pe") == 0 || given.count("ps") == 0 || given.count("ce") == 0)
    deck_fail(file, model.line, model.text, "the palpha line needs PE=, PS= and CE=");
  if (in.errors() == before && !(pa.pe < pa.ps))
    deck_fail(file, model.line, "PS",
              fmt::format("PS = {} must exceed PE = {} (dyn/cm2)", pa.ps, pa.pe));
}

void parse_vm(Cursor& in, VonMisesParams& vm, std::set<std::string>& given) {
  in.each_key({"g0", "y0"}, [&](const Token& key) {
    in.once(key, given, "this line");
    if (key.lower == "g0") {
      vm.g0 = in.number(key, kPositive);
    } else if (key.lower == "y0") {
      vm.y0 = in.number(key, {0.0, kInf});
    } else {
      in.unknown(key, "epdata (VM)", "G0, Y0 (dyn/cm2, the solid's; scaled by 1/alpha)");
    }
  });
}

void parse_sg(Cursor& in, SteinbergGuinanParams& sg, std::set<std::string>& given) {
  in.each_key({"g0", "y0", "ymax", "beta", "n", "a", "b", "epsi", "tmelt"}, [&](const Token& key) {
    in.once(key, given, "this line");
    const std::string& k = key.lower;
    if (k == "g0") {
      sg.g0 = in.number(key, kPositive);
    } else if (k == "y0") {
      sg.y0 = in.number(key, {0.0, kInf});
    } else if (k == "ymax") {
      sg.ymax = in.number(key, {0.0, kInf});
    } else if (k == "beta") {
      sg.beta = in.number(key, {0.0, kInf});
    } else if (k == "n") {
      sg.n = in.number(key, {0.0, 1.0});
    } else if (k == "a") {
      sg.a = in.number(key, {0.0, kInf});
    } else if (k == "b") {
      sg.b = in.number(key, {0.0, kInf});
    } else if (k == "epsi") {
      sg.eps_i = in.number(key, {0.0, kInf});
    } else if (k == "tmelt") {
      sg.t_melt = in.number(key, kPositive);
    } else {
      in.unknown(key, "epdata (sg)",
                 "G0, Y0, YMAX (dyn/cm2), BETA, N, A (cm2/dyn), B (1/eV), EPSI, TMELT (eV)");
    }
  });
}

}  // namespace

void parse_eos(std::string_view file, const Block& block, Deck& deck) {
  each_line(block, [&](const DeckLine& line) {
    Cursor in = Cursor::of_line(file, line, block.errors);
    const Token& first = in.next();
    if (first.lower.rfind("mat", 0) != 0)
      in.unknown(first, "eos", "mat<N> MODEL NAME [KEY = VALUE ...]");
    EosEntry e;
    e.id = material_number(in, file, first);
    e.line = line.number;
    for (const auto& other : deck.eos)
      if (other.id == e.id)
        deck_fail(file, line.number, first.text,
                  fmt::format("material {} is already defined at line {}", e.id, other.line));
    const Token& model = in.word(first);
    const Token& name = in.word(model);
    e.name = name.lower;
    if (model.lower == "mgrun") {
      e.kind = EosKind::kMieGruneisen;
      if (e.name != "copper")
        deck_fail(file, name.line, model.text,
                  fmt::format("no built-in table '{}' (allowed: copper; other materials: give "
                              "R0, CS, S1, G0, CV after the name 'copper')",
                              name.text));
      parse_mgrun(in, e.mg, e.given);
    } else if (model.lower == "ideal" || model.lower == "idgas") {
      e.kind = EosKind::kIdealGas;
      parse_ideal(in, e.gas, e.given);
    } else if (model.lower == "ve") {
      e.kind = EosKind::kVer;
      parse_ve(in, file, model, e.ve, e.given);
    } else if (model.lower == "palpha") {
      e.kind = EosKind::kPAlpha;
      parse_palpha(in, file, model, e.palpha, e.given);
    } else {
      deck_fail(
          file, model.line, first.text,
          fmt::format("'{}' is not an EOS model (allowed: mgrun, ideal, ve, palpha)", model.text));
    }
    deck.eos.push_back(std::move(e));
  });
}

void parse_epdata(std::string_view file, const Block& block, Deck& deck) {
  each_line(block, [&](const DeckLine& line) {
    Cursor in = Cursor::of_line(file, line, block.errors);
    const Token& first = in.next();
    if (first.lower == "vpdata") {
      deck.vpdata = in.word(first).text;
      deck.vpdata_line = line.number;
      if (!in.done()) in.unknown(in.peek(), "epdata (vpdata)", "one path");
      return;
    }
    if (first.lower != "matep") in.unknown(first, "epdata", "vpdata PATH, matep N MODEL NAME ...");
    EpEntry ep;
    ep.id = static_cast<int>(in.integer(first, 1, 99));
    ep.line = line.number;
    for (const auto& other : deck.ep)
      if (other.id == ep.id)
        deck_fail(file, line.number, first.text,
                  fmt::format("matep {} is already given at line {}", ep.id, other.line));
    const Token& model = in.word(first);
    const Token& name = in.word(model);
    ep.name = name.text;
    if (model.lower == "ver") {
      ep.kind = EpKind::kVer;
      while (!in.done()) {
        const Token& key = in.next();
        in.guard_if(
            key, [](const Token& t) { return ui_index(t.text).has_value(); },
            [&] {
              if (!ui_index(key.text))
                in.unknown(key, "epdata (VER)", fmt::format("the VP_data keys {}", ui_key_list()));
              for (const auto& [k, v] : ep.overrides)
                if (ui_index(k) == ui_index(key.text))
                  deck_fail(file, key.line, key.text, "given twice on this line");
              ep.overrides.emplace_back(key.text, in.number(key, {-kInf, kInf, true, true}));
            });
      }
    } else if (model.lower == "sg" || model.lower == "sgl" || model.lower == "steinberg") {
      ep.kind = EpKind::kSteinbergGuinan;
      if (name.lower != "copper")
        deck_fail(file, name.line, model.text,
                  fmt::format("no built-in Steinberg-Guinan table '{}' (allowed: copper; give "
                              "the constants after 'copper' to change them)",
                              name.text));
      parse_sg(in, ep.sg, ep.given);
    } else if (model.lower == "vm" || model.lower == "vonmises") {
      ep.kind = EpKind::kVonMises;
      parse_vm(in, ep.vm, ep.given);
    } else {
      deck_fail(file, model.line, first.text,
                fmt::format("'{}' is not a strength model (allowed: VER, SG, VM)", model.text));
    }
    deck.ep.push_back(std::move(ep));
  });
}

}  // namespace ver::hydro
