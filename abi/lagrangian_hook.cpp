// VERDRV: the Lagrangian constitutive update on a block of cells (called from the host's
// ELSG step), over ver::update_cell. Host units at the interface, model units inside; the
// per-cell loop does no string work and no allocation.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string>

#include "abi/block.hpp"
#include "abi/codes.hpp"
#include "abi/constants.hpp"
#include "abi/guard.hpp"
#include "abi/messages.hpp"
#include "abi/ver_abi.h"
#include "ep_module/update.hpp"
#include "isv/views.hpp"
#include "isv/host_units.hpp"

namespace {

namespace host = ver::isv::host;
using ver::UpdateStatus;

struct DrvBlock {
  const int *nblk, *nx;
  const double* dt;
  const double *ui, *gc, *dc, *rho, *p, *d;
  double *sig, *sv, *usm;
  int *ist, *nit;
};

bool any_null(const DrvBlock& b) {
  const void* ptrs[] = {b.dt, b.ui, b.gc, b.dc, b.rho, b.p, b.d, b.sig, b.sv, b.usm, b.ist, b.nit};
  for (const void* q : ptrs)
    if (q == nullptr) return true;
  return false;
}

ver::CellInput cell_input(const DrvBlock& b, std::size_t i, double dt_model) {
  ver::CellInput in;
  for (std::size_t j = 0; j < 6; ++j) in.D[j] = b.d[6 * i + j] * host::kStrainRate.to_model;
  in.dt = dt_model;
  in.rho_new = b.rho[i];
  in.p_old = b.p[i] * host::kPressure.to_model;
  return in;
}

/// Writes the cell's outputs when all are finite; false (nothing written) otherwise.
bool store(const DrvBlock& b, std::size_t i, std::size_t nx, const ver::CeIsv& before,
           const ver::CeIsv& after, const ver::CellResult& r) {
  std::array<double, 6> s{};
  bool ok = ver::isv::finite_thermo(after);
  for (std::size_t j = 0; j < 6; ++j) {
    s[j] = r.s[j] * host::kPressure.to_host;
    ok = ok && std::isfinite(s[j]);
  }
  const double usm = r.usm * host::kPressure.to_host;
  if (!(ok && std::isfinite(usm))) return false;
  for (std::size_t j = 0; j < 6; ++j) b.sig[6 * i + j] = s[j];
  b.usm[i] = usm;
  ver::isv::store_ce(before, after, b.sv + i * nx);
  return true;
}

std::string failure_message(const DrvBlock& b, const ver::abi::BlockFailures& f, std::size_t nblk,
                            std::size_t nx) {
  const std::size_t i = f.cell;
  const double* col = b.sv + i * nx;
  const double* d = b.d + 6 * i;
  const char* what = f.status == VER_CELL_NONFINITE
                         ? "the result is not finite"
                         : ver::describe(static_cast<UpdateStatus>(f.status));
  return fmt::format(
      "VERDRV: {} of {} cells failed (codes in IST); first: cell {}: {} (status {}): DT = {} s, "
      "RHO = {} g/cm3, P = {} dyn/cm2, D = ({}, {}, {}, {}, {}, {}) 1/s, CMS = {}, TET = {}, "
      "XI = {} erg/(g eV), RHOO = {} g/cm3, ENT = {} erg/(g eV)",
      f.count, nblk, i + 1, what, f.status, *b.dt, b.rho[i], b.p[i], d[0], d[1], d[2], d[3], d[4],
      d[5], col[ver::isv::ce::kC], col[ver::isv::ce::kTheta], col[ver::isv::ce::kChi],
      col[ver::isv::ce::kRhoOld], col[ver::isv::ce::kSOld]);
}

int verdrv(const DrvBlock& b) {
  if (!ver::abi::check_block("VERDRV", b.nblk, b.nx, VER_NX_CE, "NX")) return VER_ERR_ARGUMENT;
  if (any_null(b)) {
    ver::abi::fatal("VERDRV", "an array argument is a null pointer");
    return VER_ERR_ARGUMENT;
  }
  if (!(std::isfinite(*b.dt) && *b.dt >= 0.0)) {
    ver::abi::fatal("VERDRV",
                    fmt::format("DT = {} s: the time step must be finite and >= 0", *b.dt));
    return VER_ERR_ARGUMENT;
  }
  ver::abi::Rebuilt rebuilt;
  ver::abi::LayoutProblem problem;
  if (!ver::abi::rebuild(b.ui, b.gc, b.dc, rebuilt, problem))
    return ver::abi::report_layout("VERDRV", problem);
  const ver::UpdateConstants k = ver::update_constants(rebuilt.material);
  const ver::ModelLevels& levels = rebuilt.levels;
  const auto nblk = static_cast<std::size_t>(*b.nblk);
  const auto nx = static_cast<std::size_t>(*b.nx);
  const double dt_model = *b.dt * host::kTime.to_model;
  ver::abi::BlockFailures failures;
  for (std::size_t i = 0; i < nblk; ++i) {
    const ver::CellInput in = cell_input(b, i, dt_model);
    const ver::CeIsv before = ver::isv::load_ce(b.sv + i * nx);
    ver::CeIsv after = before;
    const ver::CellResult r = ver::update_cell(k, levels, in, after);
    int status = static_cast<int>(r.status);
    if (r.status == UpdateStatus::kOk && !store(b, i, nx, before, after, r))
      status = VER_CELL_NONFINITE;
    b.ist[i] = status;
    b.nit[3 * i + 0] = r.compaction_iterations;
    b.nit[3 * i + 1] = r.heat_iterations;
    b.nit[3 * i + 2] = r.strength_iterations;
    if (status != VER_CELL_OK) failures.record(i, status);
  }
  if (failures.count == 0) return VER_OK;
  ver::abi::bombed(failure_message(b, failures, nblk, nx));
  return failures.status == VER_CELL_NONFINITE
             ? VER_ERR_NONFINITE
             : ver::abi::update_error_code(static_cast<UpdateStatus>(failures.status));
}

}  // namespace

extern "C" void verdrv_(const int* nblk, const int* nx, const double* dt, const double* ui,
                        const double* gc, const double* dc, const double* rho, const double* p,
                        const double* d, double* sig, double* sv, double* usm, int* ist, int* nit,
                        int* ierr) {
  const DrvBlock b{nblk, nx, dt, ui, gc, dc, rho, p, d, sig, sv, usm, ist, nit};
  ver::abi::guarded("VERDRV", ierr, [&] { return verdrv(b); });
}
