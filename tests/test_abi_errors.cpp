// Bad arguments at the ABI: an error code and a message naming the value, never a crash, and
// nothing (in particular no NaN) written into the host's arrays.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "abi/ver_abi.h"
#include "tests/abi_fixture.hpp"

namespace {

using ver::test::EosBlockData;
using ver::test::HostMaterial;

constexpr double kSentinel = 12345.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class AbiErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    ver::test::register_messages();
    ASSERT_EQ(ver::test::load_deck(m_), VER_OK) << ver::test::MessageLog::get().joined();
    ver::test::MessageLog::get().take();
  }
  /// The messages since the last call, and a check that one contains each of `parts`.
  void expect_message(std::initializer_list<std::string> parts) {
    const std::string log = ver::test::MessageLog::get().joined();
    for (const auto& part : parts)
      EXPECT_NE(log.find(part), std::string::npos) << part << "\n" << log;
  }
  HostMaterial m_;
};

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

TEST_F(AbiErrors, NonPositiveBlockSize) {
  for (int n : {0, -3}) {
    EosBlockData b(1);
    ver::test::fill_eos_states(m_, b);
    b.fill_outputs(kSentinel);
    b.n = n;
    EXPECT_EQ(ver::test::call_eosvev(m_, b), VER_ERR_ARGUMENT);
    expect_message({"FATERR: EOSVEV: NBLK = " + std::to_string(n)});
    EXPECT_EQ(b.p[0], kSentinel);
    EXPECT_EQ(b.ist[0], -1);
    EXPECT_EQ(ver::test::call_eosves(m_, b), VER_ERR_ARGUMENT);
    expect_message({"FATERR: EOSVES: NBLK = " + std::to_string(n)});
    const int nx = 15, nxe = 13;
    std::vector<double> sv(15, 1.0), sve(13, kSentinel), v(1, 1.0), d(6, 0.0), sig(6, kSentinel),
        usm(1, kSentinel);
    std::vector<int> ist(1, -1), nit(3, -1);
    const double dt = 1e-7;
    int ierr = -1;
    verdrv_(&n, &nx, &dt, m_.ui.data(), m_.gc.data(), m_.dc.data(), v.data(), v.data(), d.data(),
            sig.data(), sv.data(), usm.data(), ist.data(), nit.data(), &ierr);
    EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
    expect_message({"FATERR: VERDRV: NBLK = " + std::to_string(n)});
    EXPECT_EQ(sig[0], kSentinel);
    verswp_(&n, &nx, sv.data(), &nxe, sve.data(), &ierr);
    EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
    EXPECT_EQ(sve[0], kSentinel);
    versto_(&n, &nx, v.data(), v.data(), sv.data(), &ierr);
    EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
    expect_message({"VERSWP: NBLK", "VERSTO: NBLK"});
  }
}

TEST_F(AbiErrors, LeadingDimensionTooSmall) {
  EosBlockData b(2);
  ver::test::fill_eos_states(m_, b);
  const int nxe = 12;
  int ierr = -1;
  eosvev_(&b.n, m_.ui.data(), m_.gc.data(), m_.dc.data(), &nxe, b.sve.data(), b.rho.data(),
          b.x.data(), b.p.data(), b.y.data(), b.cs.data(), b.dpdr.data(), b.dpdt.data(),
          b.dedr.data(), b.dedt.data(), b.s.data(), b.ist.data(), b.nit.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  expect_message({"NXE = 12", "at least 13"});
}

TEST_F(AbiErrors, UnknownMaterial) {
  std::vector<double> ui(VER_NUI, kSentinel);
  const std::string file = ver::test::kVpData, name = "GRAVEL";
  int ierr = -1;
  uinep_(file.data(), name.data(), ui.data(), &ierr, file.size(), name.size());
  EXPECT_EQ(ierr, VER_ERR_UNKNOWN_MATERIAL);
  expect_message({"FATERR: UINEP: material 'GRAVEL' is not in", "SAND157_RUN1"});
  EXPECT_EQ(ui[0], kSentinel);
}

TEST_F(AbiErrors, UnreadableFileAndBlankArguments) {
  std::vector<double> ui(VER_NUI, kSentinel);
  const std::string file = "/nonexistent/VP_data", name = "SAND", blank = "    ";
  int ierr = -1;
  uinep_(file.data(), name.data(), ui.data(), &ierr, file.size(), name.size());
  EXPECT_EQ(ierr, VER_ERR_INPUT);
  expect_message({"/nonexistent/VP_data"});
  uinep_(file.data(), blank.data(), ui.data(), &ierr, file.size(), blank.size());
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  expect_message({"NAME is blank"});
  uinep_(nullptr, name.data(), ui.data(), &ierr, 5, name.size());
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  uinep_(file.data(), name.data(), ui.data(), &ierr, static_cast<ver_strlen>(-1), name.size());
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);  // an absurd hidden length
  EXPECT_EQ(ui[0], kSentinel);
  ver::test::MessageLog::get().take();
}

TEST_F(AbiErrors, NanOrNegativeDensityInUi) {
  for (double rho : {kNaN, -0.4, 0.0, 3.0}) {
    HostMaterial m = m_;
    m.ui[VER_UI_RHO - 1] = rho;
    std::vector<double> gc(m.gc.begin(), m.gc.end()), dc(m.dc.begin(), m.dc.end());
    for (auto& x : m.gc) x = kSentinel;
    for (auto& x : m.dc) x = kSentinel;
    int ierr = -1;
    uinchk_(m.ui.data(), m.gc.data(), m.dc.data(), m.ec.data(), &ierr);
    EXPECT_EQ(ierr, VER_ERR_INPUT) << rho;
    expect_message({"FATERR: UINCHK", "key RHO", "allowed range"});
    for (double x : m.gc) EXPECT_EQ(x, kSentinel);
    for (double x : m.dc) EXPECT_EQ(x, kSentinel);
  }
}

TEST_F(AbiErrors, BadOptionalKeyInUi) {
  HostMaterial m = m_;
  m.ui[VER_UI_HEATX - 1] = 3.0;
  int ierr = -1;
  uinchk_(m.ui.data(), m.gc.data(), m.dc.data(), m.ec.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_INPUT);
  expect_message({"HEATX = 3 is not allowed"});
}

TEST_F(AbiErrors, BadFrameInUi) {
  HostMaterial m = m_;
  m.ui[VER_UI_FRAME - 1] = 2.0;
  int ierr = -1;
  uinchk_(m.ui.data(), m.gc.data(), m.dc.data(), m.ec.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_INPUT);
  expect_message({"FRAME = 2 is not allowed", "0 at S_n"});
}

TEST_F(AbiErrors, DeckDisagreesWithVpData) {
  HostMaterial m;
  EXPECT_EQ(ver::test::load_deck(m, "SAND", 0.4, 0.0012, 2.65), VER_ERR_DECK_MISMATCH);
  expect_message({"deck value T0 = 0.0012 g/cm3", "0.0012110726643", "allowed at most 1e-06"});
  EXPECT_EQ(m.dc[VER_DC_LAYOUT - 1], 0.0);  // nothing written
  EXPECT_EQ(m.ec[VER_EC_T0 - 1], 0.0012);
  EXPECT_EQ(ver::test::load_deck(m, "SAND", 0.41, 0.00121107266, 2.2), VER_ERR_DECK_MISMATCH);
  expect_message({"deck value R0 = 0.41 g/cm3", "RHO (initial density rho0) = 0.4",
                  "deck value CV = 2.2 g/cm3", "RHOS (solid reference density rho0s) = 2.65"});
  // Within 1e-6: accepted (the deck's 12 digits of rho0g differ by 3.6e-9).
  EXPECT_EQ(ver::test::load_deck(m, "SAND", 0.4 * (1 + 5e-7), 0.00121107266, 2.65), VER_OK);
}

TEST_F(AbiErrors, BadEosDeckValues) {
  std::vector<double> ec(VER_NEC, kSentinel);
  const double cases[][3] = {{0.4, 0.5, 2.65}, {-0.4, 0.0012, 2.65}, {0.4, kNaN, 2.65}};
  for (const auto& c : cases) {
    int ierr = -1;
    eosvei_(&c[0], &c[1], &c[2], ec.data(), &ierr);
    EXPECT_EQ(ierr, VER_ERR_INPUT);
  }
  expect_message({"T0 < R0 < CV", "R0 = -0.4 g/cm3", "T0 = nan g/cm3"});
  for (double x : ec) EXPECT_EQ(x, kSentinel);
}

TEST_F(AbiErrors, ArraysNotFilledOrChanged) {
  HostMaterial blank;
  int ierr = -1;
  uinchk_(m_.ui.data(), blank.gc.data(), blank.dc.data(), blank.ec.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_LAYOUT);  // EOSVEI not called
  expect_message({"EC was not filled by EOSVEI"});
  EosBlockData b(3);
  ver::test::fill_eos_states(m_, b);
  b.fill_outputs(kSentinel);
  HostMaterial m = m_;
  m.dc = blank.dc;
  EXPECT_EQ(ver::test::call_eosvev(m, b), VER_ERR_LAYOUT);
  expect_message({"DC was not filled by UINCHK"});
  m = m_;
  m.ui[VER_UI_Y1C - 1] *= 2.0;  // UI changed after UINCHK
  EXPECT_EQ(ver::test::call_eosvev(m, b), VER_ERR_LAYOUT);
  expect_message({"changed after UINCHK"});
  EXPECT_EQ(b.p[0], kSentinel);
}

TEST_F(AbiErrors, BadCellsInAnEosBlock) {
  EosBlockData b(8);
  ver::test::fill_eos_states(m_, b);
  b.fill_outputs(kSentinel);
  b.rho[1] = kNaN;
  b.rho[2] = -0.5;
  b.sve[13 * 3 + VER_EOS_RTET - 1] = 1.5;  // theta outside (0, 1)
  b.x[4] = -1e12;                          // erg/g: below the cold curve
  b.sve[13 * 5 + VER_EOS_XIR - 1] = kNaN;
  EXPECT_EQ(ver::test::call_eosvev(m_, b), VER_ERR_STATE);  // the first failed cell's code
  expect_message({"BOMBED: EOSVEV: 5 of 8 cells failed", "first: cell 2", "RHO = nan g/cm3"});
  EXPECT_EQ(b.ist, (std::vector<int>{0, 1, 1, 2, 3, 1, 0, 0}));
  for (int i : {1, 2, 3, 4, 5})
    for (auto* a : {&b.p, &b.y, &b.cs, &b.dpdr, &b.dpdt, &b.dedr, &b.dedt, &b.s})
      EXPECT_EQ((*a)[i], kSentinel) << i;
  for (int i : {0, 6, 7}) EXPECT_NE(b.p[i], kSentinel);
  for (auto* a : {&b.p, &b.y, &b.cs, &b.dpdr, &b.dpdt, &b.dedr, &b.dedt, &b.s})
    EXPECT_TRUE(all_finite(*a));
}

TEST_F(AbiErrors, EnergyBelowTheColdCurveNamesTheLimit) {
  EosBlockData b(2);
  ver::test::fill_eos_states(m_, b);
  b.x[1] = -1e12;
  EXPECT_EQ(ver::test::call_eosvev(m_, b), VER_ERR_EOS_RANGE);
  expect_message({"cell 2: energy below the zero-temperature limit", "E = -1000000000000 erg/g",
                  "the zero-temperature energy at this density is"});
}

TEST_F(AbiErrors, NonPositiveTemperature) {
  EosBlockData b(2);
  ver::test::fill_eos_states(m_, b);
  b.x = {0.03, 0.0};
  b.fill_outputs(kSentinel);
  EXPECT_EQ(ver::test::call_eosves(m_, b), VER_ERR_STATE);
  expect_message({"EOSVES", "cell 2", "T = 0 eV"});
  EXPECT_EQ(b.p[1], kSentinel);
}

// EOSVET has EOSVEV's conventions: bad arguments refused with a FATERR, a failed cell named in
// one BOMBED and left untouched, the other cells written.
TEST_F(AbiErrors, PhaseTemperaturesRefuseBadArgumentsAndSkipBadCells) {
  EosBlockData b(3);
  ver::test::fill_eos_states(m_, b);
  std::vector<double> t1(3, kSentinel), t2(3, kSentinel);
  b.n = 0;
  EXPECT_EQ(ver::test::call_eosvet(m_, b, t1, t2), VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVET: NBLK = 0"});
  b.n = 3;
  int ierr = -1;
  const int nxe = 13;
  eosvet_(&b.n, m_.ui.data(), m_.gc.data(), m_.dc.data(), &nxe, b.sve.data(), b.rho.data(),
          b.x.data(), t1.data(), nullptr, b.ist.data(), b.nit.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVET: an array argument is a null pointer"});
  EXPECT_EQ(t1[0], kSentinel);
  b.rho[1] = -1.0;
  EXPECT_EQ(ver::test::call_eosvet(m_, b, t1, t2), VER_ERR_STATE);
  expect_message({"BOMBED: EOSVET: 1 of 3 cells failed", "cell 2", "RHO = -1 g/cm3"});
  EXPECT_EQ(b.ist[1], VER_CELL_BAD_INPUT);
  EXPECT_EQ(t1[1], kSentinel);
  EXPECT_EQ(t2[1], kSentinel);
  for (int i : {0, 2}) {
    EXPECT_EQ(b.ist[i], VER_CELL_OK);
    EXPECT_TRUE(std::isfinite(t1[i]) && t1[i] > 0.0 && t1[i] != kSentinel);
    EXPECT_TRUE(std::isfinite(t2[i]) && t2[i] > 0.0 && t2[i] != kSentinel);
  }
}

// EOSVEW: EOSVEV's checks, and its own: NXS < 1 and a null S0 or NXS are refused with a FATERR
// naming them, nothing written; a bad cell fails as in EOSVEV whatever its start.
TEST_F(AbiErrors, StartedEnergyFormRefusesBadStartArguments) {
  EosBlockData b(3);
  ver::test::fill_eos_states(m_, b);
  b.fill_outputs(kSentinel);
  const std::vector<double> s0(3, 0.0);
  EXPECT_EQ(ver::test::call_eosvew(m_, b, 0, s0.data()), VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVEW: NXS = 0", ">= 1"});
  EXPECT_EQ(ver::test::call_eosvew(m_, b, -3, s0.data()), VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVEW: NXS = -3"});
  EXPECT_EQ(ver::test::call_eosvew(m_, b, 1, nullptr), VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVEW: NXS or S0 is a null pointer"});
  int ierr = -1;
  const int nxe = 13;
  eosvew_(&b.n, m_.ui.data(), m_.gc.data(), m_.dc.data(), &nxe, b.sve.data(), b.rho.data(),
          b.x.data(), nullptr, s0.data(), b.p.data(), b.y.data(), b.cs.data(), b.dpdr.data(),
          b.dpdt.data(), b.dedr.data(), b.dedt.data(), b.s.data(), b.ist.data(), b.nit.data(),
          &ierr);
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVEW: NXS or S0 is a null pointer"});
  b.n = 0;
  EXPECT_EQ(ver::test::call_eosvew(m_, b, 1, s0.data()), VER_ERR_ARGUMENT);
  expect_message({"FATERR: EOSVEW: NBLK = 0"});
  b.n = 3;
  for (auto* a : {&b.p, &b.y, &b.cs, &b.dpdr, &b.dpdt, &b.dedr, &b.dedt, &b.s})
    for (double v : *a) EXPECT_EQ(v, kSentinel);
  b.rho[1] = kNaN;
  EXPECT_EQ(ver::test::call_eosvew(m_, b, 1, s0.data()), VER_ERR_STATE);
  expect_message({"BOMBED: EOSVEW: 1 of 3 cells failed", "cell 2"});
  EXPECT_EQ(b.ist[1], VER_CELL_BAD_INPUT);
  EXPECT_EQ(b.p[1], kSentinel);
  EXPECT_EQ(b.s[1], kSentinel);
  EXPECT_TRUE(std::isfinite(b.p[0]) && b.p[0] != kSentinel);
}

TEST_F(AbiErrors, BadCellsInTheLagrangianUpdate) {
  const int n = 3, nx = 15;
  std::vector<double> sv(nx * n, 0.0), rho{0.41, kNaN, 0.41}, p(n, 1e6), d(6 * n, 0.0),
      sig(6 * n, kSentinel), usm(n, kSentinel);
  for (int i = 0; i < n; ++i) {
    sv[nx * i + VER_CE_CMS - 1] = m_.dc[VER_DC_C_INIT - 1];
    sv[nx * i + VER_CE_TET - 1] = m_.dc[VER_DC_THETA_INIT - 1];
    sv[nx * i + VER_CE_RHOO - 1] = 0.4;
  }
  sv[nx * 2 + VER_CE_CMS - 1] = -0.1;  // c outside (0, 1)
  std::vector<int> ist(n, -1), nit(3 * n, -1);
  const std::vector<double> sv0 = sv;
  double dt = 1e-7;
  int ierr = -1;
  verdrv_(&n, &nx, &dt, m_.ui.data(), m_.gc.data(), m_.dc.data(), rho.data(), p.data(), d.data(),
          sig.data(), sv.data(), usm.data(), ist.data(), nit.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_STATE);
  expect_message({"BOMBED: VERDRV: 2 of 3 cells failed", "cell 2", "RHO = nan g/cm3"});
  EXPECT_EQ(ist, (std::vector<int>{0, 1, 1}));
  for (int i : {1, 2}) {
    EXPECT_EQ(usm[i], kSentinel);
    for (int j = 0; j < nx; ++j) EXPECT_EQ(sv[nx * i + j], sv0[nx * i + j]);
  }
  EXPECT_TRUE(all_finite(sv));
  EXPECT_TRUE(all_finite(sig));
  dt = -1.0;
  verdrv_(&n, &nx, &dt, m_.ui.data(), m_.gc.data(), m_.dc.data(), rho.data(), p.data(), d.data(),
          sig.data(), sv.data(), usm.data(), ist.data(), nit.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  expect_message({"DT = -1 s"});
}

TEST_F(AbiErrors, SwapAndStoreRejectBadValues) {
  const int n = 2, nx = 15, nxe = 13;
  std::vector<double> sv(nx * n, 0.5), sve(nxe * n, kSentinel);
  sv[nx * 1 + VER_CE_XI - 1] = kNaN;
  int ierr = -1;
  verswp_(&n, &nx, sv.data(), &nxe, sve.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_STATE);
  expect_message({"VERSWP: 1 of 2 cells not copied", "cell 2: XI = nan in SV"});
  EXPECT_EQ(sve[0], 0.5);
  EXPECT_EQ(sve[nxe], kSentinel);
  const std::vector<double> rho{0.4, -1.0}, s{1.0, 1.0};
  versto_(&n, &nx, rho.data(), s.data(), sv.data(), &ierr);
  EXPECT_EQ(ierr, VER_ERR_STATE);
  expect_message({"VERSTO: 1 of 2 cells not stored", "cell 2: RHO = -1"});
  EXPECT_EQ(sv[nx + VER_CE_RHOO - 1], 0.5);
}

TEST_F(AbiErrors, CharacterOutputTooShort) {
  int nx = -1, ierr = -1;
  std::string namea(20, '?'), keya(100, '?');
  std::vector<double> rinit(15, kSentinel), rdim(7 * 15, kSentinel);
  std::vector<int> adv(15, -9), type(15, -9);
  uinisv_(m_.ui.data(), m_.gc.data(), m_.dc.data(), &nx, namea.data(), keya.data(), rinit.data(),
          rdim.data(), adv.data(), type.data(), &ierr, namea.size(), keya.size());
  EXPECT_EQ(ierr, VER_ERR_BUFFER);
  expect_message({"NAMEA has 20 characters and needs"});
  EXPECT_EQ(nx, -1);
  EXPECT_EQ(namea, std::string(20, '?'));
  EXPECT_EQ(keya, std::string(100, '?'));
  EXPECT_EQ(rinit[0], kSentinel);
}

TEST_F(AbiErrors, NullPointersAreReported) {
  eosvev_(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
          nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
          nullptr);  // not even IERR: a message, no crash
  expect_message({"EOSVEV: IERR is a null pointer"});
  int ierr = -1;
  const int n = 1, nxe = 13;
  eosvev_(&n, m_.ui.data(), m_.gc.data(), m_.dc.data(), &nxe, nullptr, nullptr, nullptr, nullptr,
          nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, &ierr);
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  uinchk_(nullptr, nullptr, nullptr, nullptr, &ierr);
  EXPECT_EQ(ierr, VER_ERR_ARGUMENT);
  ver::test::MessageLog::get().take();
}

TEST(AbiMessages, DefaultSinkIsStderr) {
  int ierr = -1;
  verreg_(nullptr, nullptr, nullptr, &ierr);
  ASSERT_EQ(ierr, VER_OK);
  testing::internal::CaptureStderr();
  std::vector<double> ui(VER_NUI);
  const std::string file = ver::test::kVpData, name = "NOPE";
  uinep_(file.data(), name.data(), ui.data(), &ierr, file.size(), name.size());
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(ierr, VER_ERR_UNKNOWN_MATERIAL);
  EXPECT_NE(err.find("ver: fatal error in UINEP: material 'NOPE'"), std::string::npos) << err;
  ver::test::register_messages();
}

}  // namespace
