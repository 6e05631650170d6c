#include "ep_module/vp_options.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ver {
namespace {

const OptionInfo& info(OptionKey k) {
  return kOptions[static_cast<std::size_t>(k)];
}

/// value as one of the integers 0 .. n-1.
std::optional<int> choice(double value, int n) {
  for (int i = 0; i < n; ++i)
    if (value == i) return i;
  return std::nullopt;
}

std::string invalid(OptionKey key, double value) {
  return fmt::format("{} = {} is not allowed; {}", info(key).name, value, info(key).meaning);
}

}  // namespace

std::optional<OptionKey> find_option(std::string_view upper) {
  for (const OptionInfo& o : kOptions)
    if (o.name == upper) return o.key;
  return std::nullopt;
}

std::optional<std::string> apply_option(OptionKey key, double value, MaterialOptions& options) {
  ModelLevels& l = options.levels;
  switch (key) {
    case OptionKey::STRENGTH: {
      const auto c = choice(value, 2);
      if (!c) return invalid(key, value);
      l.strength = *c == 1;
      return std::nullopt;
    }
    case OptionKey::HEATX: {
      const auto c = choice(value, 3);
      if (!c) return invalid(key, value);
      l.heat = static_cast<HeatExchange>(*c);
      return std::nullopt;
    }
    case OptionKey::COMPACT: {
      const auto c = choice(value, 2);
      if (!c) return invalid(key, value);
      l.compaction = static_cast<Compaction>(*c);
      return std::nullopt;
    }
    case OptionKey::YFIT: {
      const auto c = choice(value, 2);
      if (!c) return invalid(key, value);
      options.fit = *c == 1 ? YieldFitForm::kSelfConsistent : YieldFitForm::kAsPrinted;
      return std::nullopt;
    }
    case OptionKey::NTOL:
      if (!(value > 0.0 && value <= 1e-3)) return invalid(key, value);
      l.solver.tolerance = value;
      return std::nullopt;
    case OptionKey::NMAXIT:
      if (!(value >= 1.0 && value <= 1000.0 && value == std::floor(value)))
        return invalid(key, value);
      l.solver.max_iterations = static_cast<int>(value);
      return std::nullopt;
    case OptionKey::FRAME: {
      const auto c = choice(value, 2);
      if (!c) return invalid(key, value);
      l.frame_entropy = *c == 1;
      return std::nullopt;
    }
  }
  return invalid(key, value);
}

std::string all_option_names() {
  std::string out;
  for (const OptionInfo& o : kOptions) out += (out.empty() ? "" : ", ") + std::string(o.name);
  return out;
}

}  // namespace ver
