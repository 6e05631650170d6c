// The registry of host material kinds. A kind reads its own deck keys (the rest of its eos line
// and of its matep line), checks the states the deck gives it, writes its keys back into the
// resolved deck and builds the material. Adding a kind touches its own file and one
// registration: a line in registry.cpp, or a RegisterMaterialKind object next to the kind.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "driver_stub/hydro/input/deck.hpp"
#include "driver_stub/hydro/input/deck_reader.hpp"
#include "driver_stub/hydro/input/key_line.hpp"
#include "driver_stub/hydro/materials/host_material.hpp"

namespace ver::hydro {

/// The keys of an eos or matep line as the kind read them (each kind derives its own).
struct MaterialKeys {
  virtual ~MaterialKeys() = default;
};

class MaterialKind {
 public:
  virtual ~MaterialKind() = default;

  /// The eos line's MODEL words (the first is written in the resolved deck).
  virtual std::vector<std::string_view> eos_models() const = 0;
  /// The matep line's MODEL words of the kind's strength ({}: none); the first is written.
  virtual std::vector<std::string_view> ep_models() const { return {}; }
  /// Does the kind need its matep line (VER)?
  virtual bool needs_ep() const { return false; }
  /// Does it read VP_data (the row its eos or matep line names)?
  virtual bool needs_vp_data() const { return false; }

  /// Reads the rest of the eos line (`in` after MODEL NAME). Throws DeckError naming the file,
  /// line and key.
  virtual std::shared_ptr<const MaterialKeys> read_eos(Cursor& in, const Token& model,
                                                       const Token& name,
                                                       std::set<std::string>& given) const = 0;
  /// Reads the rest of the matep line (`in` after MODEL NAME, model one of ep_models()).
  virtual std::shared_ptr<const MaterialKeys> read_ep(Cursor& in, const Token& model,
                                                      const Token& name,
                                                      std::set<std::string>& given) const;

  /// The deck's checks of a state given to the material (a package, or the inflow when
  /// `inflow`); throws DeckError at `line`.
  virtual void check_state(const Deck& /*d*/, const EosEntry& /*e*/, int /*line*/,
                           const StateSpec& /*s*/, std::string_view /*what*/,
                           bool /*inflow*/) const {}

  /// The KEY = VALUE pairs of the resolved deck's eos and matep lines.
  virtual void write_eos(const EosEntry& e, KeyLine& k) const = 0;
  virtual void write_ep(const EpEntry& /*ep*/, KeyLine& /*k*/) const {}

  /// The material's output name (the eos line's NAME; VER: the VP_data row of its matep line).
  virtual std::string output_name(const EosEntry& e, const EpEntry* /*ep*/) const { return e.name; }
  /// The VP_data row an eos or matep line of the kind reads ("" for none).
  virtual std::string vp_row(const EosEntry& /*e*/) const { return {}; }
  virtual std::string vp_row(const EpEntry& /*ep*/) const { return {}; }

  /// The material of an eos line and its matep line (null when none). Throws DeckError.
  virtual std::unique_ptr<HostMaterial> build(const Deck& d, const EosEntry& e, const EpEntry* ep,
                                              const std::string& vp_file) const = 0;
};

/// The kinds in registration order: the built-in ones (registry.cpp), then the registered ones.
const std::vector<const MaterialKind*>& material_kinds();

/// Adds a kind (before any deck is read; the registry is not changed afterwards).
class RegisterMaterialKind {
 public:
  explicit RegisterMaterialKind(const MaterialKind& kind);
};

/// The kind whose eos (or matep) MODEL word is `word` (case-insensitive), null when none.
const MaterialKind* kind_of_eos_model(std::string_view word);
const MaterialKind* kind_of_ep_model(std::string_view word);

/// "mgrun, ideal, ve, palpha" / "VER, sg, VM": the first words of the kinds, for messages.
std::string eos_model_list();
std::string ep_model_list();

/// The keys of entry `e` as type K (the kind's own); throws std::logic_error on a mismatch.
template <class K>
const K& keys_of(const std::shared_ptr<const MaterialKeys>& keys) {
  const auto* k = dynamic_cast<const K*>(keys.get());
  if (k == nullptr) throw std::logic_error("a material line's keys are of another kind");
  return *k;
}

/// Does any material of the deck read VP_data?
bool deck_needs_vp_data(const Deck& d);

}  // namespace ver::hydro
