// The path file of `ver point` (format: docs/point.md). One statement per line: a setting
// `key = value`, or a segment `KIND key = value ...`; '#' or '!' starts a comment.
//
// Parsing never throws: the result holds either the whole path or no path and every error,
// each naming the file, the line and the key with what is allowed.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "driver_stub/point/path.hpp"
#include "ep_module/diagnostic.hpp"

namespace ver::point {

struct PathFileResult {
  std::optional<Path> path;
  std::vector<Diagnostic> errors;
};

/// Parses the text of a path file; `file` names it in the diagnostics.
PathFileResult parse_path_file(std::string_view text, std::string_view file);

/// Reads and parses a file (an unreadable file is a diagnostic).
PathFileResult read_path_file(const std::filesystem::path& file);

/// Checks of one segment that do not depend on the state (also used for paths built from
/// command-line options); `file` and the segment's line go into the diagnostics.
std::vector<Diagnostic> check_segment(const Segment& s, std::string_view file);

}  // namespace ver::point
