// Lexing of a deck: comment lines ('*' first), trailing comments ('$' or '#'), words split at
// blanks, ',' and '='; every word keeps its line number.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ver::hydro {

struct Token {
  std::string text;   // as written
  std::string lower;  // lower-cased (keywords are case-insensitive)
  int line = 0;
};

struct DeckLine {
  int number = 0;
  std::vector<Token> tokens;  // never empty
};

/// The non-empty lines of `text`, comments removed.
std::vector<DeckLine> lex_deck(std::string_view text);

/// A finite decimal number filling the whole word (a leading '+' allowed).
std::optional<double> parse_number(std::string_view word);

/// FNV-1a 64-bit hash (deck identity in restart dumps).
unsigned long long fnv1a(std::string_view bytes, unsigned long long seed = 1469598103934665603ULL);

}  // namespace ver::hydro
