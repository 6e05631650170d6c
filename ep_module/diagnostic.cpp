#include "ep_module/diagnostic.hpp"

#include <fmt/format.h>

namespace ver {

std::string Diagnostic::format() const {
  std::string out;
  if (!file.empty()) out += file;
  if (line > 0) out += fmt::format(":{}", line);
  if (!out.empty()) out += ": ";
  if (!key.empty()) out += fmt::format("key {}: ", key);
  out += message;
  return out;
}

std::string format_all(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += d.format();
  }
  return out;
}

}  // namespace ver
