// The remap-step entry points: VERSWP (CE -> EOS copy of the 13 thermodynamic values) and
// VERSTO (post-EOS store of rho and S), over isv/remap.hpp.
#include <fmt/format.h>

#include <string_view>

#include "abi/block.hpp"
#include "abi/guard.hpp"
#include "abi/messages.hpp"
#include "abi/ver_abi.h"
#include "isv/layout.hpp"
#include "isv/remap.hpp"

namespace {

struct Offender {
  std::string_view array, key;
  double value;
  std::string_view rule;
};

void report(std::string_view iam, std::string_view verb, const ver::isv::BlockOutcome& out,
            std::size_t nblk, const Offender& o) {
  ver::abi::bombed(
      fmt::format("{}: {} of {} cells not {} (left unchanged); first: cell {}: "
                  "{} = {} in {}; {}",
                  iam, out.failed, nblk, verb, out.first + 1, o.key, o.value, o.array, o.rule));
}

int verswp(const int* nblk, const int* nx, const double* sv, const int* nxe, double* sve) {
  if (!ver::abi::check_block("VERSWP", nblk, nx, VER_NX_CE, "NX") ||
      !ver::abi::check_block("VERSWP", nblk, nxe, VER_NX_EOS, "NXE"))
    return VER_ERR_ARGUMENT;
  if (sv == nullptr || sve == nullptr) {
    ver::abi::fatal("VERSWP", "SV or SVE is a null pointer");
    return VER_ERR_ARGUMENT;
  }
  const auto n = static_cast<std::size_t>(*nblk);
  const auto nx_ = static_cast<std::size_t>(*nx);
  const ver::isv::BlockOutcome out =
      ver::isv::swap_block(n, nx_, sv, static_cast<std::size_t>(*nxe), sve);
  if (out.failed == 0) return VER_OK;
  const auto& var = ver::isv::ce_variables()[out.first_slot];
  report("VERSWP", "copied", out, n,
         {"SV", var.key, sv[out.first * nx_ + out.first_slot], "every value must be finite"});
  return VER_ERR_STATE;
}

int versto(const int* nblk, const int* nx, const double* rho, const double* s, double* sv) {
  if (!ver::abi::check_block("VERSTO", nblk, nx, VER_NX_CE, "NX")) return VER_ERR_ARGUMENT;
  if (rho == nullptr || s == nullptr || sv == nullptr) {
    ver::abi::fatal("VERSTO", "RHO, S or SV is a null pointer");
    return VER_ERR_ARGUMENT;
  }
  const auto n = static_cast<std::size_t>(*nblk);
  const ver::isv::BlockOutcome out =
      ver::isv::store_block(n, static_cast<std::size_t>(*nx), rho, s, sv);
  if (out.failed == 0) return VER_OK;
  const bool density = out.first_slot == ver::isv::ce::kRhoOld;
  const Offender o =
      density ? Offender{"RHO", "RHO", rho[out.first], "the density must be finite and > 0"}
              : Offender{"S", "S", s[out.first], "the entropy must be finite"};
  report("VERSTO", "stored", out, n, o);
  return VER_ERR_STATE;
}

}  // namespace

extern "C" {

void verswp_(const int* nblk, const int* nx, const double* sv, const int* nxe, double* sve,
             int* ierr) {
  ver::abi::guarded("VERSWP", ierr, [&] { return verswp(nblk, nx, sv, nxe, sve); });
}

void versto_(const int* nblk, const int* nx, const double* rho, const double* s, double* sv,
             int* ierr) {
  ver::abi::guarded("VERSTO", ierr, [&] { return versto(nblk, nx, rho, s, sv); });
}

}  // extern "C"
