// The input-phase hooks through the C ABI: EOSVEI, UINEP, UINCHK, UINISV, EOSVEK, and the
// service routines VERABI and VERDES (docs/model.md sections 4, 5; docs/abi.md).
#include <gtest/gtest.h>

#include <string>

#include "abi/ver_abi.h"
#include "ep_module/material.hpp"
#include "tests/abi_fixture.hpp"

namespace {

using ver::test::HostMaterial;
using ver::test::kEntropy;
using ver::test::kEv;
using ver::test::kGPa;

double rel(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

class AbiInput : public ::testing::Test {
 protected:
  void SetUp() override {
    ver::test::register_messages();
    ver::test::MessageLog::get().take();
    ASSERT_EQ(ver::test::load_deck(m_), VER_OK) << ver::test::MessageLog::get().joined();
  }
  HostMaterial m_;
};

TEST_F(AbiInput, VerabiReportsTheCompiledSizes) {
  int v = 0, nui = 0, ngc = 0, ndc = 0, nec = 0, nxce = 0, nxeos = 0, ierr = -1;
  verabi_(&v, &nui, &ngc, &ndc, &nec, &nxce, &nxeos, &ierr);
  EXPECT_EQ(ierr, VER_OK);
  EXPECT_EQ(v, VER_ABI_VERSION);
  EXPECT_EQ(nui, 34);  // 27 keys + 7 optional keys (FRAME, slot 34, since issue 14)
  EXPECT_EQ(ngc, VER_NGC);
  EXPECT_EQ(ndc, VER_NDC);
  EXPECT_EQ(nec, VER_NEC);
  EXPECT_EQ(nxce, 15);
  EXPECT_EQ(nxeos, 13);
}

TEST_F(AbiInput, UinepCopiesTheRowAsReadWithOptionDefaults) {
  const auto core = ver::load_material(ver::test::kVpData, "SAND");
  ASSERT_TRUE(core.material);
  for (std::size_t i = 0; i < ver::kKeyCount; ++i)
    EXPECT_EQ(m_.ui[i], core.material->input.ui[i]) << ver::kKeys[i].name;
  EXPECT_EQ(m_.ui[VER_UI_PSI00 - 1], 150.0);  // model units, not converted
  EXPECT_EQ(m_.ui[VER_UI_LGEP1 - 1], -2.0);   // a logarithm, not converted
  EXPECT_EQ(m_.ui[VER_UI_STRENGTH - 1], 1.0);
  EXPECT_EQ(m_.ui[VER_UI_HEATX - 1], 0.0);
  EXPECT_EQ(m_.ui[VER_UI_COMPACT - 1], 0.0);
  EXPECT_EQ(m_.ui[VER_UI_YFIT - 1], 0.0);
  EXPECT_EQ(m_.ui[VER_UI_NTOL - 1], 1e-13);
  EXPECT_EQ(m_.ui[VER_UI_NMAXIT - 1], 60.0);
  EXPECT_EQ(m_.ui[VER_UI_FRAME - 1], 0.0);  // the kinetics at S_n
}

TEST_F(AbiInput, UinepNameIsCaseInsensitiveAndBlankPadded) {
  std::array<double, VER_NUI> ui{};
  const std::string file = std::string(ver::test::kVpData) + "      ";  // Fortran padding
  const std::string name = "  sand157_run2     ";
  int ierr = -1;
  uinep_(file.data(), name.data(), ui.data(), &ierr, file.size(), name.size());
  ASSERT_EQ(ierr, VER_OK) << ver::test::MessageLog::get().joined();
  EXPECT_EQ(ui[VER_UI_RHO - 1], 1.57);
  EXPECT_EQ(ui[VER_UI_Y1C - 1], 0.010);
}

TEST_F(AbiInput, GasReferenceDensityAndInitialConcentrations) {
  const double rho0g = 1.4e-4 / (0.34 * 0.34);  // g p0 / c0^2 exactly
  EXPECT_LT(rel(m_.dc[VER_DC_RHO0G - 1], rho0g), 1e-10);
  EXPECT_LT(rel(m_.dc[VER_DC_RHO0G - 1], 0.00121107266), 5e-9);  // the report's 12 digits
  const double theta = (2.65 - 0.4) / (2.65 - rho0g);
  const double c = theta * rho0g / 0.4;
  EXPECT_LT(rel(m_.dc[VER_DC_THETA_INIT - 1], theta), 1e-14);
  EXPECT_LT(rel(m_.dc[VER_DC_C_INIT - 1], c), 1e-14);
  EXPECT_EQ(m_.dc[VER_DC_RHO0 - 1], 0.4);
  EXPECT_EQ(m_.dc[VER_DC_RHO0S - 1], 2.65);
  // UINCHK replaced the deck's 12-digit T0 by the row's rho0g.
  EXPECT_EQ(m_.ec[VER_EC_T0 - 1], m_.dc[VER_DC_RHO0G - 1]);
  EXPECT_EQ(m_.ec[VER_EC_THETA_INIT - 1], m_.dc[VER_DC_THETA_INIT - 1]);
}

TEST_F(AbiInput, GlobalConstantsInHostUnits) {
  EXPECT_EQ(m_.gc[VER_GC_LAYOUT - 1], VER_LAYOUT_TAG);
  EXPECT_LT(rel(m_.gc[VER_GC_P0 - 1], 1e6), 1e-15);  // 1 bar = 1e6 dyn/cm2
  EXPECT_LT(rel(m_.gc[VER_GC_T0 - 1], 293.0 / kEv), 1e-15);
  EXPECT_EQ(m_.gc[VER_GC_UNIT_LENGTH - 1], 1.0);
  EXPECT_EQ(m_.gc[VER_GC_UNIT_MASS - 1], 1.0);
  EXPECT_LT(rel(m_.gc[VER_GC_UNIT_TIME - 1], 1e-5), 1e-15);
  EXPECT_LT(rel(m_.gc[VER_GC_UNIT_TEMPERATURE - 1], 1.0 / kEv), 1e-15);
}

TEST_F(AbiInput, DerivedConstantsMatchTheCoreInHostUnits) {
  const auto core = ver::load_material(ver::test::kVpData, "SAND");
  ASSERT_TRUE(core.material);
  const ver::DerivedConstants& d = core.material->dc;
  const auto& dc = m_.dc;
  EXPECT_LT(rel(dc[VER_DC_CVG - 1], d.cvg * kEntropy), 1e-15);
  EXPECT_LT(rel(dc[VER_DC_CVS - 1], 7.5e-4 * kEntropy), 1e-15);  // 0.75 J/(g K) in erg/(g eV)
  EXPECT_LT(rel(dc[VER_DC_BULK - 1], 2.65 * 4.057 * 4.057 * kGPa), 1e-15);
  EXPECT_LT(rel(dc[VER_DC_SHEAR - 1], 2.65 * 3.43 * 3.43 * kGPa), 1e-15);
  EXPECT_EQ(dc[VER_DC_POISSON - 1], d.poisson);
  EXPECT_LT(rel(dc[VER_DC_EDOT1 - 1], 1e-2), 1e-14);  // 1/s
  EXPECT_LT(rel(dc[VER_DC_EDOT2 - 1], 1e3), 1e-14);
  EXPECT_LT(rel(dc[VER_DC_TAU0_C - 1], d.compression.tau0 * 1e-5), 1e-15);  // s
  EXPECT_LT(rel(dc[VER_DC_D0_C - 1], d.compression.D0 * kGPa), 1e-15);
  EXPECT_LT(rel(dc[VER_DC_TAU0_T - 1], d.tension.tau0 * 1e-5), 1e-15);
  EXPECT_LT(rel(dc[VER_DC_D0_T - 1], d.tension.D0 * kGPa), 1e-15);
  EXPECT_EQ(dc[VER_DC_FIT_FORM - 1], 0.0);
  // The frozen sound speed of the sand at rest is about 4 km/s (docs/eos.md).
  EXPECT_GT(dc[VER_DC_CS_INIT - 1], 3.5e5);
  EXPECT_LT(dc[VER_DC_CS_INIT - 1], 4.5e5);
}

TEST_F(AbiInput, UinchkLogsASummary) {
  int ierr = -1;
  uinchk_(m_.ui.data(), m_.gc.data(), m_.dc.data(), m_.ec.data(), &ierr);
  ASSERT_EQ(ierr, VER_OK);
  const std::string log = ver::test::MessageLog::get().joined();
  EXPECT_NE(log.find("LOGMES: VER: rho0 = 0.4 g/cm3"), std::string::npos) << log;
}

TEST_F(AbiInput, DeckOptionsOverrideTheRow) {
  HostMaterial m = m_;
  m.ui[VER_UI_YFIT - 1] = 1.0;
  m.ui[VER_UI_HEATX - 1] = 1.0;
  int ierr = -1;
  uinchk_(m.ui.data(), m.gc.data(), m.dc.data(), m.ec.data(), &ierr);
  ASSERT_EQ(ierr, VER_OK) << ver::test::MessageLog::get().joined();
  EXPECT_EQ(m.dc[VER_DC_FIT_FORM - 1], 1.0);
  const auto core =
      ver::load_material(ver::test::kVpData, "SAND", ver::YieldFitForm::kSelfConsistent);
  ASSERT_TRUE(core.material);
  EXPECT_LT(rel(m.dc[VER_DC_TAU0_C - 1], core.material->dc.compression.tau0 * 1e-5), 1e-15);
  EXPECT_NE(m.dc[VER_DC_TAU0_C - 1], m_.dc[VER_DC_TAU0_C - 1]);
}

TEST_F(AbiInput, UinisvRegistersTheFifteenCeVariables) {
  int nx = 0, ierr = -1;
  std::string namea(500, '?'), keya(100, '?');
  std::array<double, 15> rinit{};
  std::array<double, 7 * 15> rdim{};
  std::array<int, 15> iadvct{}, itype{};
  uinisv_(m_.ui.data(), m_.gc.data(), m_.dc.data(), &nx, namea.data(), keya.data(), rinit.data(),
          rdim.data(), iadvct.data(), itype.data(), &ierr, namea.size(), keya.size());
  ASSERT_EQ(ierr, VER_OK) << ver::test::MessageLog::get().joined();
  EXPECT_EQ(nx, 15);
  const std::string keys = "E11|E22|E12|E23|E31|CMS|TET|XI|LM11|LM22|LM12|LM23|LM31|RHOO|ENT";
  EXPECT_EQ(keya, keys + std::string(100 - keys.size(), ' '));
  EXPECT_EQ(namea.find('?'), std::string::npos);
  EXPECT_EQ(namea.substr(0, 19), "strain deviator e11");
  for (int j : {0, 1, 2, 3, 4, 7, 8, 9, 10, 11, 12, 14}) EXPECT_EQ(rinit[j], 0.0) << j;
  EXPECT_EQ(rinit[VER_CE_CMS - 1], m_.dc[VER_DC_C_INIT - 1]);
  EXPECT_EQ(rinit[VER_CE_TET - 1], m_.dc[VER_DC_THETA_INIT - 1]);
  EXPECT_EQ(rinit[VER_CE_RHOO - 1], 0.4);
  auto dims = [&](int var) {
    const double* r = rdim.data() + 7 * (var - 1);
    return std::array<double, 7>{r[0], r[1], r[2], r[3], r[4], r[5], r[6]};
  };
  EXPECT_EQ(dims(VER_CE_E11), (std::array<double, 7>{3, -1, 0, 0, 0, 0, 0}));  // cm3/g
  EXPECT_EQ(dims(VER_CE_CMS), (std::array<double, 7>{}));
  EXPECT_EQ(dims(VER_CE_XI), (std::array<double, 7>{2, 0, -2, -1, 0, 0, 0}));   // erg/(g eV)
  EXPECT_EQ(dims(VER_CE_RHOO), (std::array<double, 7>{-3, 1, 0, 0, 0, 0, 0}));  // g/cm3
  EXPECT_EQ(dims(VER_CE_ENT), dims(VER_CE_XI));
  const std::array<int, 15> advect{0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 2, 2};
  const std::array<int, 15> types{5, -5, -5, -5, -5, 1, 1, 1, 5, -5, -5, -5, -5, 1, 1};
  EXPECT_EQ(iadvct, advect);
  EXPECT_EQ(itype, types);
}

TEST_F(AbiInput, EosvekRegistersTheThirteenEosVariables) {
  int nx = 0, ierr = -1;
  std::string namea(400, ' '), keya(80, ' ');
  std::array<double, 13> rinit{};
  std::array<double, 7 * 13> rdim{};
  std::array<int, 13> iadvct{}, itype{};
  eosvek_(m_.ec.data(), &nx, namea.data(), keya.data(), rinit.data(), rdim.data(), iadvct.data(),
          itype.data(), &ierr, namea.size(), keya.size());
  ASSERT_EQ(ierr, VER_OK);
  EXPECT_EQ(nx, 13);
  EXPECT_EQ(keya.substr(0, keya.find(' ')),
            "ER11|ER22|ER12|ER23|ER31|CRMS|RTET|XIR|LMR11|LMR22|LMR12|LMR23|LMR31");
  EXPECT_EQ(rinit[VER_EOS_CRMS - 1], m_.dc[VER_DC_C_INIT - 1]);
  EXPECT_EQ(rinit[VER_EOS_RTET - 1], m_.dc[VER_DC_THETA_INIT - 1]);
  EXPECT_EQ(rinit[VER_EOS_XIR - 1], 0.0);
  const std::array<int, 13> advect{0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(iadvct, advect);
  EXPECT_EQ(itype[VER_EOS_ER11 - 1], VER_ITYPE_DEV5_FIRST);
  EXPECT_EQ(itype[VER_EOS_ER22 - 1], VER_ITYPE_DEV5_NEXT);
}

TEST_F(AbiInput, EosvekBeforeUinchkUsesTheDeckValues) {
  std::array<double, VER_NEC> ec{};
  const double r0 = 0.4, t0 = 0.00121107266, cv = 2.65;
  int ierr = -1;
  eosvei_(&r0, &t0, &cv, ec.data(), &ierr);
  ASSERT_EQ(ierr, VER_OK);
  EXPECT_EQ(ec[VER_EC_T0 - 1], t0);
  EXPECT_EQ(ec[VER_EC_THETA_INIT - 1], (cv - r0) / (cv - t0));
  EXPECT_LT(rel(ec[VER_EC_THETA_INIT - 1], m_.dc[VER_DC_THETA_INIT - 1]), 1e-9);
}

TEST_F(AbiInput, VerdesDescribesEveryCode) {
  for (int code : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 99}) {
    std::string text(80, '?');
    int ierr = -1;
    verdes_(&code, text.data(), &ierr, text.size());
    EXPECT_EQ(ierr, VER_OK) << code;
    EXPECT_EQ(text.find('?'), std::string::npos) << text;
    EXPECT_NE(text[0], ' ') << code;
  }
  const int unknown = 42;
  std::string text(10, '?');
  int ierr = -1;
  verdes_(&unknown, text.data(), &ierr, text.size());
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  EXPECT_EQ(text, "unknown er");  // truncated to LEN(TEXT)
}

}  // namespace
