// Reading helpers of the deck parser: the deck split into blocks ("control ... endcontrol"),
// and a cursor over a block's words that reads "key [=] value" with range checks.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "driver_stub/hydro/input/deck_lexer.hpp"

namespace ver::hydro {

struct Block {
  std::string name;  // lower case: control, mesh, eos, epdata, diatom, boundary, tracer, edit
  int line = 0;      // of the opening keyword
  std::vector<DeckLine> lines;  // between the opening and the closing line
};

/// Splits the lexed deck into its blocks; the opening word may carry words after it on the
/// same line (`title Copper on sand`), kept as the block's first line. Throws DeckError for an
/// unknown block keyword or a block without its end.
std::vector<Block> split_blocks(std::string_view file, const std::vector<DeckLine>& lines);

/// An interval of allowed values; `open` ends exclude the bound.
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string text() const;  // "(0, 0.9]"
};

/// Walks the words of a block (or of one line) in order.
class Cursor {
 public:
  Cursor(std::string_view file, std::vector<Token> tokens, int end_line);
  static Cursor of_block(std::string_view file, const Block& block);
  static Cursor of_line(std::string_view file, const DeckLine& line);

  bool done() const { return pos_ >= tokens_.size(); }
  const Token& peek() const;
  const Token& next();  // throws DeckError at the end
  /// The number after `key`, checked against `range`.
  double number(const Token& key, const Range& range);
  /// An integer after `key` in [lo, hi].
  long integer(const Token& key, long lo, long hi);
  /// Records `key` (lower case, or `as`) in `seen`; throws "given twice in WHERE" if it was.
  void once(const Token& key, std::set<std::string>& seen, std::string_view where,
            std::string_view as = {}) const;
  /// The next word after `key` (any text).
  const Token& word(const Token& key);
  /// Throws "unknown keyword 'x' in BLOCK (allowed: ...)".
  [[noreturn]] void unknown(const Token& key, std::string_view block,
                            std::string_view allowed) const;
  std::string_view file() const { return file_; }

 private:
  std::string file_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int end_line_ = 0;
};

}  // namespace ver::hydro
