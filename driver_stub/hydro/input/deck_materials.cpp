// The `eos ... endeos` and `epdata ... endepdata` blocks.
#include <fmt/format.h>

#include <cctype>
#include <string>

#include "driver_stub/hydro/input/deck_blocks.hpp"
#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/materials/material_kind.hpp"

namespace ver::hydro {

namespace {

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

}  // namespace

// Every line is read (each_line): an error of one line is recorded and the next line read. The
// keys after MODEL NAME are the kind's (material_kind.hpp); its first error ends that line.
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
    e.kind = kind_of_eos_model(model.lower);
    if (e.kind == nullptr)
      deck_fail(
          file, model.line, first.text,
          fmt::format("'{}' is not an EOS model (allowed: {})", model.text, eos_model_list()));
    e.model = e.kind->eos_models().front();
    e.keys = e.kind->read_eos(in, model, name, e.given);  // the kind reads its own keys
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
    ep.kind = kind_of_ep_model(model.lower);
    if (ep.kind == nullptr)
      deck_fail(
          file, model.line, first.text,
          fmt::format("'{}' is not a strength model (allowed: {})", model.text, ep_model_list()));
    ep.model = ep.kind->ep_models().front();
    ep.keys = ep.kind->read_ep(in, model, name, ep.given);  // the kind reads its own keys
    deck.ep.push_back(std::move(ep));
  });
}

}  // namespace ver::hydro
