// A VER material ready for use: the VP_data row, its global and derived constants, and the
// EOS constants in model units.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "eos_module/constants.hpp"
#include "eos_module/mixture.hpp"
#include "ep_module/derived.hpp"
#include "ep_module/diagnostic.hpp"
#include "ep_module/vp_data.hpp"

namespace ver {

struct Material {
  std::string name;
  VerInput input;
  GlobalConstants gc;
  DerivedConstants dc;
  eos::MixtureConstants eos;
  MaterialOptions options;  // model levels and solver controls (optional VP_data keys)

  /// Reference state of docs/model.md section 2: both phases at their reference densities, S = chi
  /// = 0.
  eos::MixtureIsv initial_isv() const;
};

eos::MixtureConstants eos_constants(const VerInput& in, const GlobalConstants& gc,
                                    const DerivedConstants& dc);

struct MaterialResult {
  std::optional<Material> material;
  std::vector<Diagnostic> errors;
};

/// From a validated VP_data record; diagnostics carry the record's file and line.
/// The yield-fit form is the row's YFIT unless `form` overrides it.
MaterialResult make_material(const MaterialRecord& record,
                             std::optional<YieldFitForm> form = std::nullopt);

/// Reads `vp_data` and builds the material `name` (case-insensitive).
MaterialResult load_material(const std::filesystem::path& vp_data, std::string_view name,
                             std::optional<YieldFitForm> form = std::nullopt);

}  // namespace ver
