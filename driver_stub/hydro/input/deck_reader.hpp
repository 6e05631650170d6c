// Reading helpers of the deck parser: the deck split into blocks ("control ... endcontrol"),
// and a cursor over a block's words that reads "key [=] value" with range checks. With an error
// collector (DeckErrors) the reading goes on after an error: the cursor records it and resumes
// at the next key, so that one pass reports every independent error.
#pragma once

#include <functional>
#include <initializer_list>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/input/deck_lexer.hpp"

namespace ver::hydro {

struct Block {
  std::string name;  // lower case: control, mesh, eos, epdata, diatom, boundary, tracer, edit
  int line = 0;      // of the opening keyword
  std::vector<DeckLine> lines;   // between the opening and the closing line
  DeckErrors* errors = nullptr;  // where its parser records errors (none: it throws)
};

/// Splits the lexed deck into its blocks; the opening word may carry words after it on the
/// same line (`title Copper on sand`), kept as the block's first line. An unknown block keyword
/// or a block without its end is an error: recorded in `errors` (the lines up to the next block
/// keyword are skipped; an unclosed block ends where the next one opens), or thrown without it.
std::vector<Block> split_blocks(std::string_view file, const std::vector<DeckLine>& lines,
                                DeckErrors* errors = nullptr);

/// Runs `read` on every line of `block`; a DeckError it throws is recorded in block.errors and
/// the next line is read (rethrown when the block has no collector).
void each_line(const Block& block, const std::function<void(const DeckLine&)>& read);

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
  Cursor(std::string_view file, std::vector<Token> tokens, int end_line,
         DeckErrors* errors = nullptr);
  static Cursor of_block(std::string_view file, const Block& block);  // block.errors
  static Cursor of_line(std::string_view file, const DeckLine& line, DeckErrors* errors = nullptr);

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

  /// Runs `read` for one key already taken; a DeckError it throws is recorded and the cursor
  /// skips the key's values: it resumes at the next word in `keys` (lower case) or at the first
  /// word of a later line. Without a collector the error is rethrown.
  void guard(const Token& key, std::span<const std::string_view> keys,
             const std::function<void()>& read);
  /// The same with the keys given by a test (the VP_data keys of a VER matep line).
  void guard_if(const Token& key, const std::function<bool(const Token&)>& is_key,
                const std::function<void()>& read);
  /// Takes every key up to the end, each read by `read` under guard().
  void each_key(std::span<const std::string_view> keys,
                const std::function<void(const Token&)>& read);
  void each_key(std::initializer_list<std::string_view> keys,
                const std::function<void(const Token&)>& read) {
    each_key(std::span<const std::string_view>(keys.begin(), keys.size()), read);
  }
  /// Records an error (a missing key, a rule between keys) and goes on; throws without a
  /// collector.
  void report(int line, std::string_view keyword, std::string_view message) const;
  /// The errors recorded so far in the whole deck (0 without a collector): a block compares
  /// the count before and after its keys to skip the rules that depend on them.
  std::size_t errors() const { return errors_ == nullptr ? 0 : errors_->count(); }
  DeckErrors* collector() const { return errors_; }

 private:
  std::string file_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int end_line_ = 0;
  DeckErrors* errors_ = nullptr;
};

}  // namespace ver::hydro
