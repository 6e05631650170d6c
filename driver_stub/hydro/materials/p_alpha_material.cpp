// The P-alpha comparator (docs/palpha.md): eos line `palpha ROW [R0= PE= PS= N= CE=]` over the
// solid of VP_data row ROW, with the optional von Mises strength `matep N VM NAME [G0= Y0=]`.
// One extra variable, the solid volume fraction 1/alpha.
#include "driver_stub/hydro/materials/p_alpha_material.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro/materials/material_kind.hpp"

namespace ver::hydro {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Range kPositive{0.0, kInf, true, true};

struct PAlphaKeys final : MaterialKeys {
  PAlphaParams pa;
};

struct VmKeys final : MaterialKeys {
  VonMisesParams vm;
};

class PAlphaHostMaterial final : public HostMaterial {
 public:
  PAlphaHostMaterial(PAlphaMaterial m, bool strength) : m_(std::move(m)), strength_(strength) {
    // the solid volume fraction 1/alpha, volume-weighted: the remap then conserves the solid
    // volume, so that alpha rho = (mass) / (solid volume) stays consistent
    vars_.push_back(ExtraVariable{"solid volume fraction 1/alpha", "PHIS", Advect::kVolume, 1,
                                  1.0 / m_.model.alpha0()});
  }

  const PAlphaMaterial& model() const { return m_; }

  double initial_value(const StateSpec& s) const override {
    if (s.energy) return *s.energy;
    const PAlpha& pa = m_.model;
    if (s.pressure) return pa.energy_at_pressure(s.density, *s.pressure);
    return pa.energy_at_temperature(s.density, s.temperature.value_or(pa.solid().t0()));
  }
  std::string density_problem(const Insert& ins) const override {
    const double r0 = m_.model.rho0();
    if (std::abs(ins.state.density - r0) <= 1e-6 * r0) return {};
    return fmt::format(
        "package '{}': density {} differs from the P-alpha material's R0 = {} (the row's RHO "
        "unless the palpha line sets R0)",
        ins.name, ins.state.density, r0);
  }
  std::string inflow(const StateSpec& /*s*/, InflowState& /*out*/) const override {
    return "an inflow of a P-alpha material is not supported (use a host material)";
  }

  BlockFailure update_strength(const MaterialSpan& b, double dt, BlockCalls& c) const override {
    if (!strength_) return {};
    const ScopedClock clock(c.strength_clock, b.n);  // G, Y scaled by 1/alpha at the step's start
    m_.strength.update_block(b.n, dt, b.xv, b.nxv, b.d, b.s, b.shear);
    return {};
  }

  /// Trial: alpha along its path from (alpha, p); final: alpha frozen but for the crush curve,
  /// stored.
  BlockFailure eos(EosStage stage, const MaterialSpan& b, const EosIo& io,
                   BlockCalls& c) const override {
    const ScopedClock clock(c.eos_clock, b.n);
    const bool trial = stage == EosStage::kTrial;
    return call(b, io, trial ? b.p : nullptr, trial ? ElasticRule::kPath : ElasticRule::kFrozen,
                !trial);
  }

  /// alpha(n+1) at the new (rho, e).
  BlockFailure commit(const MaterialSpan& b, const EosIo& io, BlockCalls& /*c*/) const override {
    return call(b, io, b.p, ElasticRule::kPath, true);
  }

  BlockFailure finish(const MaterialSpan& b, BlockCalls& c) const override {
    if (strength_) {
      const ScopedClock clock(c.strength_clock, 0);  // cells counted by the update
      m_.strength.shear_block(b.n, b.xv, b.nxv, b.shear);
    }
    set_usm(b, strength_);
    return {};
  }

 private:
  BlockFailure call(const MaterialSpan& b, const EosIo& io, const double* p_old, ElasticRule rule,
                    bool store) const {
    PAlphaCell failed;
    const int bad = m_.model.eos_block(b.n, io.rho, io.e, p_old, b.xv, b.nxv, rule, store, io.p,
                                       io.T, io.cs, io.dpde, &failed);
    return bad >= 0 ? block_failure(bad, describe(failed)) : BlockFailure{};
  }

  PAlphaMaterial m_;
  bool strength_ = false;
};

class PAlphaKind final : public MaterialKind {
 public:
  std::vector<std::string_view> eos_models() const override { return {"palpha"}; }
  std::vector<std::string_view> ep_models() const override { return {"VM", "vonmises"}; }
  bool needs_vp_data() const override { return true; }

  /// mat<N> palpha ROW [R0= PE= PS= N= CE=]; PE, PS, CE required.
  std::shared_ptr<const MaterialKeys> read_eos(Cursor& in, const Token& model,
                                               const Token& /*name*/,
                                               std::set<std::string>& given) const override {
    auto keys = std::make_shared<PAlphaKeys>();
    PAlphaParams& pa = keys->pa;
    const std::size_t before = in.errors();
    in.each_key({"r0", "pe", "ps", "n", "ce"}, [&](const Token& key) {
      in.once(key, given, "this line");
      if (key.lower == "r0") {
        pa.r0 = in.number(key, kPositive);
      } else if (key.lower == "pe") {
        pa.pe = in.number(key, kPositive);
      } else if (key.lower == "ps") {
        pa.ps = in.number(key, kPositive);
      } else if (key.lower == "n") {
        pa.n = in.number(key, {0.0, 10.0, true, false});
      } else if (key.lower == "ce") {
        pa.ce = in.number(key, kPositive);
      } else {
        in.unknown(key, "eos (palpha)",
                   "R0 (g/cm3), PE, PS (dyn/cm2), N, CE (cm/s); the solid is the VP_data row "
                   "named after 'palpha'");
      }
    });
    // a key given with a bad value is reported once, not again as missing (no cascade)
    if (given.count("pe") == 0 || given.count("ps") == 0 || given.count("ce") == 0)
      deck_fail(in.file(), model.line, model.text, "the palpha line needs PE=, PS= and CE=");
    if (in.errors() == before && !(pa.pe < pa.ps))
      deck_fail(in.file(), model.line, "PS",
                fmt::format("PS = {} must exceed PE = {} (dyn/cm2)", pa.ps, pa.pe));
    return keys;
  }

  std::shared_ptr<const MaterialKeys> read_ep(Cursor& in, const Token& /*model*/,
                                              const Token& /*name*/,
                                              std::set<std::string>& given) const override {
    auto keys = std::make_shared<VmKeys>();
    in.each_key({"g0", "y0"}, [&](const Token& key) {
      in.once(key, given, "this line");
      if (key.lower == "g0") {
        keys->vm.g0 = in.number(key, kPositive);
      } else if (key.lower == "y0") {
        keys->vm.y0 = in.number(key, {0.0, kInf});
      } else {
        in.unknown(key, "epdata (VM)", "G0, Y0 (dyn/cm2, the solid's; scaled by 1/alpha)");
      }
    });
    return keys;
  }

  void check_state(const Deck& d, const EosEntry& e, int line, const StateSpec& s,
                   std::string_view what, bool inflow) const override {
    const double r0 = keys_of<PAlphaKeys>(e.keys).pa.r0;
    if (r0 > 0.0 && std::abs(s.density - r0) > 1e-6 * r0)
      deck_fail(d.file, line, "density",
                fmt::format("{}: density {} differs from the P-alpha material's R0 = {} (its "
                            "initial distension is RHOS / R0)",
                            what, s.density, r0));
    if (inflow)
      deck_fail(d.file, line, "inflow",
                "an inflow of a P-alpha material is not supported (use a host material)");
  }

  void write_eos(const EosEntry& e, KeyLine& k) const override {
    const PAlphaParams& pa = keys_of<PAlphaKeys>(e.keys).pa;
    if (pa.r0 > 0.0)
      k.add("R0", pa.r0);
    else
      k.unset("R0", "the row's RHO");
    k.add("PE", pa.pe);
    k.add("PS", pa.ps);
    k.add("N", pa.n);
    k.add("CE", pa.ce);
  }

  void write_ep(const EpEntry& ep, KeyLine& k) const override {
    const VonMisesParams& vm = keys_of<VmKeys>(ep.keys).vm;
    if (vm.g0 > 0.0)
      k.add("G0", vm.g0);
    else
      k.unset("G0", "the row's rho0s b0^2");
    if (vm.y0 >= 0.0)
      k.add("Y0", vm.y0);
    else
      k.unset("Y0", "the row's Y1C");
  }

  std::string vp_row(const EosEntry& e) const override { return e.name; }

  std::unique_ptr<HostMaterial> build(const Deck& d, const EosEntry& e, const EpEntry* ep,
                                      const std::string& vp_file) const override {
    const VonMisesParams* vm = ep != nullptr ? &keys_of<VmKeys>(ep->keys).vm : nullptr;
    return std::make_unique<PAlphaHostMaterial>(
        make_p_alpha(d.file, e.line, e.name, keys_of<PAlphaKeys>(e.keys).pa, vm, vp_file),
        ep != nullptr);
  }
};

}  // namespace

const MaterialKind& p_alpha_kind() {
  static const PAlphaKind kind;
  return kind;
}

const PAlphaMaterial* p_alpha_of(const HostMaterial& m) {
  const auto* p = dynamic_cast<const PAlphaHostMaterial*>(&m);
  return p != nullptr ? &p->model() : nullptr;
}

}  // namespace ver::hydro
