// VERDRV (the Lagrangian update on a block) against ver::update_cell, bit for bit, and a
// host cycle through the hooks in the order of the host contract (ver_abi.h, A13):
// VERDRV -> host energy update -> VERSWP -> EOSVEV -> VERSTO.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "abi/ver_abi.h"
#include "ep_module/material.hpp"
#include "ep_module/update.hpp"
#include "isv/host_units.hpp"
#include "isv/views.hpp"
#include "tests/abi_fixture.hpp"

namespace {

namespace host = ver::isv::host;
using ver::test::HostMaterial;

/// A block for VERDRV in host units.
struct DrvData {
  int n = 0, nx = 0;
  double dt = 0.0;
  std::vector<double> rho, p, d, sig, sv, usm;
  std::vector<int> ist, nit;
  DrvData(int cells, int leading)
      : n(cells),
        nx(leading),
        rho(cells),
        p(cells),
        d(6 * cells),
        sig(6 * cells, 0.0),
        sv(static_cast<std::size_t>(leading) * cells),
        usm(cells, 0.0),
        ist(cells, -1),
        nit(3 * cells, -1) {}
};

int call_verdrv(const HostMaterial& m, DrvData& b) {
  int ierr = -1;
  verdrv_(&b.n, &b.nx, &b.dt, m.ui.data(), m.gc.data(), m.dc.data(), b.rho.data(), b.p.data(),
          b.d.data(), b.sig.data(), b.sv.data(), b.usm.data(), b.ist.data(), b.nit.data(), &ierr);
  return ierr;
}

/// Initial extra variables from UINISV, uniaxial compression rho0 -> rho0 (1 + 0.3 i/n) over
/// dt = 0.1 us, pressure at n between p0 and 0.1 GPa.
DrvData compression_block(const HostMaterial& m, int n, int nx) {
  DrvData b(n, nx);
  int nxr = 0, ierr = -1;
  std::string names(500, ' '), keys(100, ' ');
  std::vector<double> rinit(15), rdim(7 * 15);
  std::vector<int> adv(15), type(15);
  uinisv_(m.ui.data(), m.gc.data(), m.dc.data(), &nxr, names.data(), keys.data(), rinit.data(),
          rdim.data(), adv.data(), type.data(), &ierr, names.size(), keys.size());
  EXPECT_EQ(ierr, VER_OK);
  b.dt = 1e-7;  // s
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 15; ++j) b.sv[nx * i + j] = rinit[j];
    const double f = static_cast<double>(i + 1) / n;
    b.rho[i] = 0.4 * (1.0 + 0.3 * f);
    b.p[i] = 1e6 + 1e9 * f;                         // dyn/cm2
    b.d[6 * i] = -std::log(b.rho[i] / 0.4) / b.dt;  // 1/s
    b.d[6 * i + 3] = 1e3 * f;                       // a shear component
  }
  return b;
}

/// The C++ core's update of cell i of a VERDRV block (host units converted to the model's): its
/// result, the extra variables at n and the host column VERDRV should write (the block's column
/// with the CE group stored).
struct CoreCell {
  ver::CellResult result;
  ver::CeIsv before;
  std::vector<double> sv;
};

CoreCell core_update(const ver::UpdateConstants& k, const ver::ModelLevels& levels,
                     const DrvData& in, int i) {
  ver::CellInput ci;
  for (int j = 0; j < 6; ++j) ci.D[j] = in.d[6 * i + j] * host::kStrainRate.to_model;
  ci.dt = in.dt * host::kTime.to_model;
  ci.rho_new = in.rho[i];
  ci.p_old = in.p[i] * host::kPressure.to_model;
  ver::CeIsv isv = ver::isv::load_ce(in.sv.data() + in.nx * i);
  CoreCell cell{ver::update_cell(k, levels, ci, isv), ver::isv::load_ce(in.sv.data() + in.nx * i),
                std::vector<double>(in.sv.begin() + in.nx * i, in.sv.begin() + in.nx * (i + 1))};
  ver::isv::store_ce(cell.before, isv, cell.sv.data());
  return cell;
}

class AbiDrv : public ver::test::SandDeckAndCore {};

TEST_F(AbiDrv, EqualsUpdateCellBitForBit) {
  DrvData b = compression_block(m_, 33, 16);  // NX = 16 > 15: a spare host row
  for (int i = 0; i < b.n; ++i) b.sv[b.nx * i + 15] = 42.0;
  const DrvData in = b;
  ASSERT_EQ(call_verdrv(m_, b), VER_OK) << ver::test::MessageLog::get().joined();
  const ver::UpdateConstants k = ver::update_constants(core_);
  const ver::ModelLevels levels;
  for (int i = 0; i < b.n; ++i) {
    const CoreCell cell = core_update(k, levels, in, i);
    const ver::CellResult& r = cell.result;
    ASSERT_EQ(r.status, ver::UpdateStatus::kOk) << i;
    EXPECT_EQ(b.ist[i], VER_CELL_OK);
    for (int j = 0; j < 6; ++j) EXPECT_EQ(b.sig[6 * i + j], r.s[j] * host::kPressure.to_host);
    EXPECT_EQ(b.usm[i], r.usm * host::kPressure.to_host);
    EXPECT_EQ(b.nit[3 * i + VER_NIT_COMPACTION - 1], r.compaction_iterations);
    EXPECT_EQ(b.nit[3 * i + VER_NIT_HEAT - 1], r.heat_iterations);
    EXPECT_EQ(b.nit[3 * i + VER_NIT_STRENGTH - 1], r.strength_iterations);
    const std::vector<double>& expect = cell.sv;
    for (int j = 0; j < b.nx; ++j) EXPECT_EQ(b.sv[b.nx * i + j], expect[j]) << i << " " << j;
    EXPECT_EQ(b.sv[b.nx * i + 15], 42.0);
    // Physics seen from the host: compaction, deviator trace-free, tension positive.
    EXPECT_LT(b.sv[b.nx * i + VER_CE_TET - 1], in.sv[in.nx * i + VER_CE_TET - 1]);
    const double* s = b.sig.data() + 6 * i;
    EXPECT_NEAR(s[0] + s[1] + s[2], 0.0, 1e-9 * std::abs(s[0]));
    EXPECT_LT(s[0], 0.0);  // compressed along x: s11 < 0 (positive in tension)
    EXPECT_GT(b.usm[i], 0.0);
  }
}

// UI(FRAME) = 1 (VP_data FRAME = 1): VERDRV solves the kinetics at the frame's entropy, bit for
// bit the C++ update with ModelLevels::frame_entropy, and not what the default FRAME = 0 gives.
TEST_F(AbiDrv, FrameOneIsTheFrameEntropySolve) {
  ASSERT_EQ(m_.ui[VER_UI_FRAME - 1], 0.0);  // the shipped SAND row: the default
  HostMaterial m = m_;
  m.ui[VER_UI_FRAME - 1] = 1.0;
  int ierr = -1;
  uinchk_(m.ui.data(), m.gc.data(), m.dc.data(), m.ec.data(), &ierr);
  ASSERT_EQ(ierr, VER_OK);
  DrvData frame = compression_block(m, 12, 15), at_n = compression_block(m_, 12, 15);
  const DrvData in = frame;
  ASSERT_EQ(call_verdrv(m, frame), VER_OK) << ver::test::MessageLog::get().joined();
  ASSERT_EQ(call_verdrv(m_, at_n), VER_OK) << ver::test::MessageLog::get().joined();
  const ver::UpdateConstants k = ver::update_constants(core_);
  ver::ModelLevels levels;
  levels.frame_entropy = true;
  int differ = 0;
  for (int i = 0; i < frame.n; ++i) {
    const CoreCell cell = core_update(k, levels, in, i);
    const ver::CellResult& r = cell.result;
    ASSERT_EQ(r.status, ver::UpdateStatus::kOk) << i;
    EXPECT_EQ(r.frame_fallbacks, 0) << i;
    EXPECT_GT(r.S_frame, cell.before.S_old)
        << i;  // the step's dissipation raised the frame's entropy
    for (int j = 0; j < 6; ++j) EXPECT_EQ(frame.sig[6 * i + j], r.s[j] * host::kPressure.to_host);
    const std::vector<double>& expect = cell.sv;
    for (int j = 0; j < frame.nx; ++j) EXPECT_EQ(frame.sv[frame.nx * i + j], expect[j]) << i;
    const int tet = frame.nx * i + VER_CE_TET - 1;
    if (frame.sv[tet] != at_n.sv[tet]) ++differ;
  }
  EXPECT_EQ(differ, frame.n);  // every cell's theta moved with the frame
}

TEST_F(AbiDrv, FrozenChiKeepsTheHostBits) {
  HostMaterial m = m_;
  m.ui[VER_UI_HEATX - 1] = 1.0;  // adiabatic phases: chi is frozen
  int ierr = -1;
  uinchk_(m.ui.data(), m.gc.data(), m.dc.data(), m.ec.data(), &ierr);
  ASSERT_EQ(ierr, VER_OK);
  DrvData b = compression_block(m, 8, 15);
  for (int i = 0; i < b.n; ++i) b.sv[15 * i + VER_CE_XI - 1] = 0.1234567890123e9 * (i + 1);
  const DrvData in = b;
  ASSERT_EQ(call_verdrv(m, b), VER_OK) << ver::test::MessageLog::get().joined();
  for (int i = 0; i < b.n; ++i)
    EXPECT_EQ(b.sv[15 * i + VER_CE_XI - 1], in.sv[15 * i + VER_CE_XI - 1]);
}

TEST_F(AbiDrv, HostCycleThroughTheHooks) {
  // One cell compressed along x at 1e5 1/s for 40 cycles of 0.1 us.
  const int n = 1, nx = 15, nxe = 13;
  DrvData b = compression_block(m_, 1, nx);
  std::vector<double> sve(nxe), e(1, 0.0), p(1), T(1), cs(1), dpdr(1), dpdt(1), dedr(1), dedt(1),
      S(1);
  std::vector<int> ist(1), nit(1);
  double rho = 0.4;
  b.p[0] = m_.gc[VER_GC_P0 - 1];
  double theta_prev = b.sv[VER_CE_TET - 1];
  for (int cycle = 0; cycle < 40; ++cycle) {
    const double D11 = -1e5;
    const double rho_new = rho * std::exp(-D11 * b.dt);
    b.rho[0] = rho_new;
    for (int j = 0; j < 6; ++j) b.d[j] = 0.0;
    b.d[0] = D11;
    ASSERT_EQ(call_verdrv(m_, b), VER_OK) << cycle << ver::test::MessageLog::get().joined();
    // host: e += dt/rho_half sigma:D with sigma = s - p I (work of the step)
    const double work = b.sig[0] * D11 - b.p[0] * D11;
    e[0] += b.dt * work / (0.5 * (rho + rho_new));
    rho = rho_new;
    int ierr = -1;
    verswp_(&n, &nx, b.sv.data(), &nxe, sve.data(), &ierr);
    ASSERT_EQ(ierr, VER_OK);
    eosvev_(&n, m_.ui.data(), m_.gc.data(), m_.dc.data(), &nxe, sve.data(), &rho, e.data(),
            p.data(), T.data(), cs.data(), dpdr.data(), dpdt.data(), dedr.data(), dedt.data(),
            S.data(), ist.data(), nit.data(), &ierr);
    ASSERT_EQ(ierr, VER_OK) << cycle << ver::test::MessageLog::get().joined();
    versto_(&n, &nx, &rho, S.data(), b.sv.data(), &ierr);
    ASSERT_EQ(ierr, VER_OK);
    EXPECT_LE(b.sv[VER_CE_TET - 1], theta_prev);
    EXPECT_GT(p[0], 0.0);
    theta_prev = b.sv[VER_CE_TET - 1];
    b.p[0] = p[0];
  }
  EXPECT_GT(rho, 0.4 * 1.4);              // compressed by exp(0.4)
  EXPECT_GT(p[0], m_.gc[VER_GC_P0 - 1]);  // pressure has risen
  EXPECT_GT(b.sv[VER_CE_ENT - 1], 0.0);   // dissipation raised the entropy
  EXPECT_EQ(b.sv[VER_CE_RHOO - 1], rho);
}

}  // namespace
