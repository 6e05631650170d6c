#include "abi/constants.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "abi/dc_table.hpp"
#include "isv/host_units.hpp"

namespace ver::abi {
namespace {

using isv::host_factor;
namespace host = isv::host;

using dc_table::kRows;

// The generated header and the tables it was generated from.
static_assert(kDcCount == VER_NDC && kDcPrivate == VER_DC_PRIVATE);
constexpr std::size_t kPrivateCount = static_cast<std::size_t>(dc_table::private_count());

static_assert(static_cast<std::size_t>(VER_NUI) == kKeyCount + kOptionCount);
static_assert(VER_UI_STRENGTH - 1 == kKeyCount + static_cast<int>(OptionKey::STRENGTH) &&
              VER_UI_HEATX - 1 == kKeyCount + static_cast<int>(OptionKey::HEATX) &&
              VER_UI_COMPACT - 1 == kKeyCount + static_cast<int>(OptionKey::COMPACT) &&
              VER_UI_YFIT - 1 == kKeyCount + static_cast<int>(OptionKey::YFIT) &&
              VER_UI_NTOL - 1 == kKeyCount + static_cast<int>(OptionKey::NTOL) &&
              VER_UI_NMAXIT - 1 == kKeyCount + static_cast<int>(OptionKey::NMAXIT) &&
              VER_UI_FRAME - 1 == kKeyCount + static_cast<int>(OptionKey::FRAME));

bool fail(LayoutProblem& p, const char* array, int slot, double value, const char* what) {
  p = LayoutProblem{array, slot, value, what};
  return false;
}

}  // namespace

void options_to_ui(const MaterialOptions& o, double* ui) {
  const ModelLevels& l = o.levels;
  ui[at(VER_UI_STRENGTH)] = l.strength ? 1.0 : 0.0;
  ui[at(VER_UI_HEATX)] = static_cast<double>(static_cast<int>(l.heat));
  ui[at(VER_UI_COMPACT)] = static_cast<double>(static_cast<int>(l.compaction));
  ui[at(VER_UI_YFIT)] = o.fit == YieldFitForm::kSelfConsistent ? 1.0 : 0.0;
  ui[at(VER_UI_NTOL)] = l.solver.tolerance;
  ui[at(VER_UI_NMAXIT)] = static_cast<double>(l.solver.max_iterations);
  ui[at(VER_UI_FRAME)] = l.frame_entropy ? 1.0 : 0.0;
}

std::vector<std::string> ui_to_options(const double* ui, MaterialOptions& options) {
  std::vector<std::string> errors;
  for (const OptionInfo& o : kOptions) {
    const double value = ui[kKeyCount + static_cast<std::size_t>(o.key)];
    if (auto error = apply_option(o.key, value, options)) errors.push_back(std::move(*error));
  }
  return errors;
}

GcArray make_gc(const Material& m) {
  GcArray gc{};
  gc[at(VER_GC_LAYOUT)] = VER_LAYOUT_TAG;
  gc[at(VER_GC_P0)] = m.gc.p0 * host::kPressure.to_host;
  gc[at(VER_GC_T0)] = m.gc.T0 * host::kTemperature.to_host;
  gc[at(VER_GC_UNIT_LENGTH)] = host_factor(units::kLength).to_host;
  gc[at(VER_GC_UNIT_MASS)] = host_factor(units::Dimension{0, 1, 0, 0}).to_host;
  gc[at(VER_GC_UNIT_TIME)] = host::kTime.to_host;
  gc[at(VER_GC_UNIT_TEMPERATURE)] = host::kTemperature.to_host;
  return gc;
}

DcArray make_dc(const Material& m, const double* ui, double cs_init) {
  DcArray dc{};
  dc[at(VER_DC_LAYOUT)] = VER_LAYOUT_TAG;
  const DcSource source{m.input, m.dc, cs_init};
  std::size_t private_slot = at(VER_DC_PRIVATE);
  for (std::size_t i = 0; i < kRows.size(); ++i) {
    const DcRow& row = kRows[i];
    const double value = row.value(source);
    dc[at(dc_table::kFirstRow) + i] = value * host_factor(row.dimension).to_host;
    if (row.in_private) dc[private_slot++] = value;
  }
  dc[at(VER_DC_CHECKSUM)] = checksum(ui, dc.data());
  return dc;
}

EcArray make_ec(double r0, double t0, double cv) {
  EcArray ec{};
  const double theta = (cv - r0) / (cv - t0);
  ec[at(VER_EC_LAYOUT)] = VER_LAYOUT_TAG;
  ec[at(VER_EC_R0)] = r0;
  ec[at(VER_EC_T0)] = t0;
  ec[at(VER_EC_CV)] = cv;
  ec[at(VER_EC_THETA_INIT)] = theta;
  ec[at(VER_EC_C_INIT)] = theta * t0 / r0;
  return ec;
}

double checksum(const double* ui, const double* dc) {
  // FNV-1a style mixing of one 64-bit word per step, in 4 independent lanes (so that the
  // per-call cost is not one long dependency chain), folded at the end.
  std::uint64_t lane[4] = {0xcbf29ce484222325ULL, 0x84222325cbf29ce4ULL, 0x9e3779b97f4a7c15ULL,
                           0xc2b2ae3d27d4eb4fULL};
  std::size_t n = 0;
  auto mix = [&](double x) {
    std::uint64_t& h = lane[n++ % 4];
    h ^= std::bit_cast<std::uint64_t>(x);
    h *= 0x100000001b3ULL;
    h ^= h >> 29;
  };
  for (std::size_t i = 0; i < VER_NUI; ++i) mix(ui[i]);
  for (std::size_t p = 0; p < kPrivateCount; ++p) mix(dc[at(VER_DC_PRIVATE) + p]);
  std::uint64_t h = 0;
  for (std::uint64_t l : lane) h = (h ^ l) * 0x100000001b3ULL;
  return static_cast<double>(h >> 16);  // 48 bits: exact in a double
}

bool ec_filled(const double* ec, LayoutProblem& problem) {
  if (ec[at(VER_EC_LAYOUT)] != VER_LAYOUT_TAG)
    return fail(problem, "EC", VER_EC_LAYOUT, ec[at(VER_EC_LAYOUT)], "EC was not filled by EOSVEI");
  return true;
}

bool rebuild(const double* ui, const double* gc, const double* dc, Rebuilt& out,
             LayoutProblem& problem) {
  if (gc[at(VER_GC_LAYOUT)] != VER_LAYOUT_TAG)
    return fail(problem, "GC", VER_GC_LAYOUT, gc[at(VER_GC_LAYOUT)], "GC was not filled by UINCHK");
  if (dc[at(VER_DC_LAYOUT)] != VER_LAYOUT_TAG)
    return fail(problem, "DC", VER_DC_LAYOUT, dc[at(VER_DC_LAYOUT)], "DC was not filled by UINCHK");
  if (dc[at(VER_DC_CHECKSUM)] != checksum(ui, dc))
    return fail(problem, "DC", VER_DC_CHECKSUM, dc[at(VER_DC_CHECKSUM)],
                "UI or the private part of DC changed after UINCHK (checksum mismatch)");
  Material& m = out.material;
  for (const OptionInfo& o : kOptions) {
    const double value = ui[kKeyCount + static_cast<std::size_t>(o.key)];
    if (apply_option(o.key, value, m.options))  // (cannot fail for a UI checked by UINCHK)
      return fail(problem, "UI", static_cast<int>(kKeyCount + static_cast<std::size_t>(o.key)) + 1,
                  value, "an optional key of UI is out of range");
  }
  out.levels = m.options.levels;
  for (std::size_t i = 0; i < kKeyCount; ++i) m.input.ui[i] = ui[i];
  m.gc = global_constants(m.input);
  std::size_t private_slot = at(VER_DC_PRIVATE);
  for (const DcRow& row : kRows)
    if (row.in_private) row.restore(m.dc, dc[private_slot++]);
  m.eos = eos_constants(m.input, m.gc, m.dc);
  return true;
}

}  // namespace ver::abi
