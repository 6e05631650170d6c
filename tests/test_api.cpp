// The C++ API (api/ver.hpp) gives what the core gives: the same parameters, EOS states, cell
// updates and Hugoniot points, bit for bit, for the report's sand.
#include <gtest/gtest.h>

#include "api/ver.hpp"
#include "eos_module/hugoniot.hpp"
#include "ep_module/material.hpp"
#include "ep_module/update.hpp"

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
  EXPECT_EQ(ver::api::Material::parameter_names().size(), 33u);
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
  const auto back = b.api.temperature_form(0.5, api.T, isv);
  EXPECT_NEAR(back.e, 0.3, 1e-12);
  EXPECT_FALSE(b.api.energy_form(-1.0, 0.0, isv).ok);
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
  }
  const auto one = b.api.hugoniot(ver::api::HugoniotKind::kSolid, 1.0, 1.0, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].ok);
  EXPECT_EQ(one[0].p, 1.0);
}

}  // namespace
