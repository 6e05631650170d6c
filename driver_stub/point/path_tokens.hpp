// Lexing of one line of a path file: comments stripped, words split at blanks and '='.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ver::point {

/// The words of a line; "=" is a word of its own. '#' and '!' start a comment.
std::vector<std::string> tokenize(std::string_view line);

/// A finite decimal number (a leading '+' allowed), nothing else on the word.
std::optional<double> parse_number(std::string_view word);

/// Lower-cased copy (keys and keywords are case-insensitive).
std::string lower(std::string_view word);

}  // namespace ver::point
