#include "driver_stub/point/path_settings.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <functional>
#include <optional>

#include "driver_stub/point/path_tokens.hpp"

namespace ver::point {

namespace {

/// A real in [lo, hi] (lo excluded when `open_low`).
std::optional<double> real_in(std::string_view word, double lo, double hi, bool open_low) {
  const std::optional<double> v = parse_number(word);
  if (!v || *v > hi || *v < lo || (open_low && *v == lo)) return std::nullopt;
  return v;
}

/// An integer in [lo, hi].
std::optional<long> integer_in(std::string_view word, long lo, long hi) {
  const std::optional<double> v = parse_number(word);
  if (!v || *v != std::floor(*v) || *v < static_cast<double>(lo) || *v > static_cast<double>(hi))
    return std::nullopt;
  return static_cast<long>(*v);
}

struct Setting {
  std::string_view key;
  std::string_view allowed;                            // for messages
  std::function<bool(Path&, std::string_view)> apply;  // false: the value is not allowed
};

template <class T>
bool assign(std::optional<T> v, T& target) {
  if (!v) return false;
  target = *v;
  return true;
}

template <class T>
bool assign_optional(std::optional<T> v, std::optional<T>& target) {
  if (!v) return false;
  target = *v;
  return true;
}

const std::array<Setting, 16>& settings() {
  static const std::array<Setting, 16> table{{
      {"tolerance", "a real in (0, 0.1]",
       [](Path& p, std::string_view w) {
         return assign(real_in(w, 0.0, 0.1, true), p.step.tolerance);
       }},
      {"global_tolerance", "0 (off) or a real in (0, 0.1]",
       [](Path& p, std::string_view w) {
         return assign(real_in(w, 0.0, 0.1, false), p.step.global_tolerance);
       }},
      {"control", "sigma11, theta or both",
       [](Path& p, std::string_view w) {
         return assign(control_variable_from(lower(w)), p.step.variable);
       }},
      {"max_strain_step", "a real in (0, 0.1]",
       [](Path& p, std::string_view w) {
         return assign(real_in(w, 0.0, 0.1, true), p.step.max_strain_step);
       }},
      {"min_steps", "an integer in [1, 10000000]",
       [](Path& p, std::string_view w) {
         const auto v = integer_in(w, 1, 10000000);
         if (v) p.step.min_steps = static_cast<int>(*v);
         return v.has_value();
       }},
      {"dt", "a time step in s, a real in (0, 1]",
       [](Path& p, std::string_view w) {
         return assign(real_in(w, 0.0, 1.0, true), p.step.fixed_dt);
       }},
      {"max_steps", "an integer in [1, 1000000000]",
       [](Path& p, std::string_view w) {
         return assign(integer_in(w, 1, 1000000000), p.step.max_steps);
       }},
      {"energy_tolerance", "a real in [1e-16, 1e-6]",
       [](Path& p, std::string_view w) {
         return assign(real_in(w, 1e-16, 1e-6, false), p.solve.energy_tolerance);
       }},
      {"energy_max_iterations", "an integer in [1, 1000]",
       [](Path& p, std::string_view w) {
         const auto v = integer_in(w, 1, 1000);
         if (v) p.solve.energy_max_iterations = static_cast<int>(*v);
         return v.has_value();
       }},
      {"stress_tolerance", "a real in [1e-15, 1e-3]",
       [](Path& p, std::string_view w) {
         return assign(real_in(w, 1e-15, 1e-3, false), p.solve.stress_tolerance);
       }},
      {"stress_max_iterations", "an integer in [1, 1000]",
       [](Path& p, std::string_view w) {
         const auto v = integer_in(w, 1, 1000);
         if (v) p.solve.stress_max_iterations = static_cast<int>(*v);
         return v.has_value();
       }},
      {"strength", "on or off",
       [](Path& p, std::string_view w) {
         const std::string v = lower(w);
         if (v != "on" && v != "off") return false;
         p.levels.strength = v == "on";
         return true;
       }},
      {"heat", "kinetic, adiabatic or equilibrium",
       [](Path& p, std::string_view w) {
         return assign_optional(heat_exchange_from(lower(w)), p.levels.heat);
       }},
      {"compaction", "kinetic or equilibrium",
       [](Path& p, std::string_view w) {
         return assign_optional(compaction_from(lower(w)), p.levels.compaction);
       }},
      {"kernel_tolerance", "a real in (0, 1e-3]",
       [](Path& p, std::string_view w) {
         return assign_optional(real_in(w, 0.0, 1e-3, true), p.levels.kernel_tolerance);
       }},
      {"kernel_max_iterations", "an integer in [1, 1000]",
       [](Path& p, std::string_view w) {
         const auto v = integer_in(w, 1, 1000);
         if (v) p.levels.kernel_max_iterations = static_cast<int>(*v);
         return v.has_value();
       }},
  }};
  return table;
}

}  // namespace

SettingResult apply_setting(Path& path, std::string_view key, std::string_view value) {
  for (const Setting& s : settings()) {
    if (s.key != key) continue;
    if (s.apply(path, value)) return {};
    return {SettingOutcome::kBadValue,
            fmt::format("'{}' is not allowed (allowed: {})", value, s.allowed)};
  }
  return {SettingOutcome::kUnknownKey, ""};
}

std::string setting_keys() {
  std::string out;
  for (const Setting& s : settings()) out += (out.empty() ? "" : ", ") + std::string(s.key);
  return out;
}

}  // namespace ver::point
