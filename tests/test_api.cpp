// The C++ API (api/ver.hpp) gives what the core gives: the same parameters, EOS states, cell
// updates and Hugoniot points, bit for bit, for the report's sand.
#include <gtest/gtest.h>

#include "api/ver.hpp"
#include "eos_module/hugoniot.hpp"
#include "ep_module/material.hpp"
#include "ep_module/update.hpp"
#include "ep_module/vp_data.hpp"
#include "ep_module/vp_keys.hpp"

namespace {

struct Both {
  ver::api::Material api;
  ver::Material core;
};

Both sand() {
  std::string error;
  auto api = ver::api::Material::load(VER_DATA_DIR "/VP_data", "SAND", &error);
  EXPECT_TRUE(api.has_value()) << error;
  auto core = ver::load_material(VER_DATA_DIR "/VP_data", "sand");
  EXPECT_TRUE(core.material.has_value());
  return {*api, *core.material};
}

TEST(Api, ParametersAreTheRowAsRead) {
  const Both b = sand();
  EXPECT_EQ(b.api.parameter("RHO"), b.core.input[ver::Key::RHO]);
  EXPECT_EQ(b.api.parameter("AHTS"), b.core.input[ver::Key::AHTS]);
  EXPECT_EQ(b.api.parameter("NMAXIT"), 60.0);
  EXPECT_FALSE(b.api.parameter("NOPE").has_value());
  EXPECT_EQ(b.api.parameter("FRAME"), 0.0);
  EXPECT_EQ(ver::api::Material::parameter_names().size(), 34u);
}

TEST(Api, UnknownMaterialNamesTheFile) {
  std::string error;
  EXPECT_FALSE(ver::api::Material::load(VER_DATA_DIR "/VP_data", "nylon", &error).has_value());
  EXPECT_NE(error.find("VP_data"), std::string::npos) << error;
}

TEST(Api, EosFormsEqualTheCore) {
  const Both b = sand();
  const ver::eos::MixtureIsv isv = b.core.initial_isv();
  const auto core = ver::eos::energy_form(b.core.eos, 0.5, 0.3, isv);
  const auto api = b.api.energy_form(0.5, 0.3, isv);
  ASSERT_TRUE(api.ok) << api.status;
  EXPECT_EQ(api.p, core.mix.p);
  EXPECT_EQ(api.T, core.mix.T);
  EXPECT_EQ(api.S, core.S);
  EXPECT_EQ(api.cs, core.cs);
  EXPECT_EQ(api.rho_gas, core.phases.rho1);
  EXPECT_EQ(api.rho_solid, core.phases.rho2);
  EXPECT_EQ(api.code, 0);
  const auto back = b.api.temperature_form(0.5, api.T, isv);
  EXPECT_NEAR(back.e, 0.3, 1e-12);
  const auto bad = b.api.energy_form(-1.0, 0.0, isv);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.code, static_cast<int>(ver::eos::energy_form(b.core.eos, -1.0, 0.0, isv).status));
  EXPECT_NE(bad.code, 0);
}

TEST(Api, UpdateEqualsTheCore) {
  const Both b = sand();
  ver::CeIsv api_isv = b.api.initial_state();
  ver::CeIsv core_isv = api_isv;
  EXPECT_EQ(api_isv.rho_old, 0.4);
  ver::api::CellInput in;
  in.D = {-1e-3, 0.0, 0.0, 0.0, 0.0, 0.0};
  in.dt = 1e-2;
  in.rho_new = 0.4 * (1.0 + 1e-5);
  in.p_old = 1e-4;
  const ver::api::CellResult api = b.api.update(in, api_isv);
  const ver::CellResult core =
      ver::update_cell(ver::update_constants(b.core), b.core.options.levels,
                       ver::CellInput{in.D, in.dt, in.rho_new, in.p_old}, core_isv);
  ASSERT_TRUE(api.ok) << api.status;
  EXPECT_EQ(api.s, core.s);
  EXPECT_EQ(api.usm, core.usm);
  EXPECT_EQ(api_isv.theta, core_isv.theta);
  EXPECT_EQ(api_isv.e, core_isv.e);
  EXPECT_NE(api.s[0], 0.0);
  EXPECT_EQ(api.code, 0);
  in.dt = -1.0;
  const ver::api::CellResult bad = b.api.update(in, api_isv);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.code, static_cast<int>(ver::UpdateStatus::kBadInput));
}

TEST(Api, HugoniotEqualsTheCore) {
  const Both b = sand();
  const auto o = ver::eos::origin(b.core.eos, ver::eos::HugoniotKind::kPte, 0.4, b.core.dc.c_init);
  const auto core = ver::eos::hugoniot(b.core.eos, o, 0.1, 10.0, 5);
  const auto api = b.api.hugoniot(ver::api::HugoniotKind::kMixture, 0.1, 10.0, 5);
  ASSERT_EQ(api.size(), core.size());
  for (std::size_t i = 0; i < api.size(); ++i) {
    EXPECT_TRUE(api[i].ok);
    EXPECT_EQ(api[i].Us, core[i].Us);
    EXPECT_EQ(api[i].rho, core[i].rho);
    EXPECT_EQ(api[i].rho_solid, core[i].rho2);
    EXPECT_EQ(api[i].code, 0);
  }
  const auto one = b.api.hugoniot(ver::api::HugoniotKind::kSolid, 1.0, 1.0, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].ok);
  EXPECT_EQ(one[0].p, 1.0);
}

TEST(Api, ValuesReplaceKeysOfTheRow) {
  // A calibration's trial value: the row with PSI00 replaced equals the row with the file so
  // edited (the derived constants follow), and an unknown key is an error naming it.
  std::string error;
  const auto m =
      ver::api::Material::load(VER_DATA_DIR "/VP_data", "SAND", {{"PSI00", 300.0}}, &error);
  ASSERT_TRUE(m.has_value()) << error;
  EXPECT_EQ(m->parameter("PSI00"), 300.0);
  EXPECT_EQ(m->parameter("RHO"), 0.4);
  auto data = ver::read_vp_data(VER_DATA_DIR "/VP_data");
  ver::MaterialRecord record = *data.find("SAND");
  record.input[ver::Key::PSI00] = 300.0;
  const ver::Material core = *ver::make_material(record, std::nullopt).material;
  ver::CeIsv api_isv = m->initial_state(), core_isv = api_isv;
  const ver::api::CellInput in{{-1e-3, 0.0, 0.0, 0.0, 0.0, 0.0}, 1e-2, 0.4 * (1.0 + 1e-5), 1e-4};
  const auto api = m->update(in, api_isv);
  const auto ref = ver::update_cell(ver::update_constants(core), core.options.levels,
                                    ver::CellInput{in.D, in.dt, in.rho_new, in.p_old}, core_isv);
  EXPECT_EQ(api.s, ref.s);
  EXPECT_EQ(api_isv.theta, core_isv.theta);
  const auto base = ver::api::Material::load(VER_DATA_DIR "/VP_data", "SAND");
  ver::CeIsv base_isv = base->initial_state();
  EXPECT_NE(base->update(in, base_isv).s, api.s);  // PSI00 matters for this step
  EXPECT_FALSE(ver::api::Material::load(VER_DATA_DIR "/VP_data", "SAND", {{"PSI0", 1.0}}, &error));
  EXPECT_NE(error.find("'PSI0' is not a VP_data key"), std::string::npos) << error;
  EXPECT_FALSE(
      ver::api::Material::load(VER_DATA_DIR "/VP_data", "nylon", {{"PSI00", 1.0}}, &error));
  EXPECT_NE(error.find("nylon"), std::string::npos) << error;
}

}  // namespace
