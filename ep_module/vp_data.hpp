// VP_data reader (report 4.1.3). Format: see docs/vp_data.md.
//
// Reading never throws and never crashes on arbitrary bytes; a result either holds every
// material of the file fully read and validated, or no material at all and the list of
// errors (nothing half-read is kept).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ep_module/diagnostic.hpp"
#include "ep_module/vp_keys.hpp"
#include "ep_module/vp_options.hpp"

namespace ver {

/// One material row of a VP_data file.
struct MaterialRecord {
  std::string name;  // upper case, as the row is keyed
  VerInput input;    // the 27 values, model input units
  std::string file;
  int first_line = 0;                           // line of the row's name
  std::array<int, kKeyCount> key_line{};        // line where each key was given
  MaterialOptions options;                      // optional keys (model levels, solver controls)
  std::array<int, kOptionCount> option_line{};  // 0 when the option took its default
};

struct VpData {
  std::vector<MaterialRecord> materials;
  std::vector<Diagnostic> errors;
  bool ok() const { return errors.empty(); }
  /// Case-insensitive lookup; nullptr when absent.
  const MaterialRecord* find(std::string_view name) const;
};

/// Parses and validates text; `file` names the source in diagnostics.
VpData parse_vp_data(std::string_view text, std::string_view file);

/// Reads a file (an unreadable file is a diagnostic, not an exception).
VpData read_vp_data(const std::filesystem::path& path);

/// Physical checks of one record (ranges of each key and cross-key rules); empty when valid.
/// Each diagnostic names the file, the key's line, the key and the allowed range.
std::vector<Diagnostic> validate(const MaterialRecord& record);

}  // namespace ver
