#include "driver_stub/point/path.hpp"

#include <array>
#include <utility>

namespace ver::point {

namespace {

template <class E, std::size_t N>
std::optional<E> lookup(const std::array<std::pair<std::string_view, E>, N>& table,
                        std::string_view word) {
  for (const auto& [text, value] : table)
    if (text == word) return value;
  return std::nullopt;
}

template <class E, std::size_t N>
std::string_view reverse(const std::array<std::pair<std::string_view, E>, N>& table, E value) {
  for (const auto& [text, v] : table)
    if (v == value) return text;
  return "?";
}

constexpr std::array<std::pair<std::string_view, PathKind>, 4> kPathKinds{{
    {"uniaxial_strain", PathKind::kUniaxialStrain},
    {"uniaxial_stress", PathKind::kUniaxialStress},
    {"hydrostatic", PathKind::kHydrostatic},
    {"constant_pressure", PathKind::kConstantPressure},
}};

constexpr std::array<std::pair<std::string_view, EndKind>, 3> kEnds{{
    {"duration", EndKind::kDuration},
    {"density", EndKind::kDensity},
    {"strain", EndKind::kStrain},
}};

constexpr std::array<std::pair<std::string_view, ControlVariable>, 3> kControls{{
    {"sigma11", ControlVariable::kSigma11},
    {"theta", ControlVariable::kTheta},
    {"both", ControlVariable::kBoth},
}};

constexpr std::array<std::pair<std::string_view, HeatExchange>, 3> kHeat{{
    {"kinetic", HeatExchange::kKinetic},
    {"adiabatic", HeatExchange::kAdiabatic},
    {"equilibrium", HeatExchange::kEquilibrium},
}};

constexpr std::array<std::pair<std::string_view, Compaction>, 2> kCompaction{{
    {"kinetic", Compaction::kKinetic},
    {"equilibrium", Compaction::kEquilibrium},
}};

}  // namespace

ModelLevels LevelChoice::apply(ModelLevels base) const {
  if (strength) base.strength = *strength;
  if (heat) base.heat = *heat;
  if (compaction) base.compaction = *compaction;
  if (kernel_tolerance) base.solver.tolerance = *kernel_tolerance;
  if (kernel_max_iterations) base.solver.max_iterations = *kernel_max_iterations;
  return base;
}

std::string_view name(PathKind kind) {
  return reverse(kPathKinds, kind);
}
std::optional<PathKind> path_kind_from(std::string_view word) {
  return lookup(kPathKinds, word);
}
std::string_view name(EndKind end) {
  return reverse(kEnds, end);
}
std::string_view name(ControlVariable v) {
  return reverse(kControls, v);
}
std::optional<ControlVariable> control_variable_from(std::string_view word) {
  return lookup(kControls, word);
}
std::string_view name(HeatExchange h) {
  return reverse(kHeat, h);
}
std::optional<HeatExchange> heat_exchange_from(std::string_view word) {
  return lookup(kHeat, word);
}
std::string_view name(Compaction c) {
  return reverse(kCompaction, c);
}
std::optional<Compaction> compaction_from(std::string_view word) {
  return lookup(kCompaction, word);
}

bool end_allowed(PathKind kind, EndKind end) {
  switch (kind) {
    case PathKind::kUniaxialStrain:
    case PathKind::kHydrostatic:
      return true;
    case PathKind::kUniaxialStress:
      return end != EndKind::kDensity;
    case PathKind::kConstantPressure:
      return end == EndKind::kDuration;
  }
  return false;
}

}  // namespace ver::point
