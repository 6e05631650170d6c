// An input error: where it is (file, line, key) and what is allowed.
#pragma once

#include <string>
#include <vector>

namespace ver {

struct Diagnostic {
  std::string file;
  int line = 0;     // 1-based; 0 when the error is not tied to a line
  std::string key;  // VP_data key, deck keyword or argument name; "" when none applies
  std::string message;

  /// "file:line: key KEY: message" (parts that are empty are left out).
  std::string format() const;
};

/// All diagnostics joined by newlines.
std::string format_all(const std::vector<Diagnostic>& diagnostics);

}  // namespace ver
