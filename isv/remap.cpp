#include "isv/remap.hpp"

#include <cmath>

#include "isv/layout.hpp"

namespace ver::isv {
namespace {

void record(BlockOutcome& out, std::size_t cell, std::size_t slot) {
  if (out.failed++ == 0) {
    out.first = cell;
    out.first_slot = slot;
  }
}

}  // namespace

BlockOutcome swap_block(std::size_t nblk, std::size_t nx, const double* sv, std::size_t nxe,
                        double* sve) {
  BlockOutcome out;
  for (std::size_t i = 0; i < nblk; ++i) {
    const double* from = sv + i * nx;
    std::size_t bad = kEosCount;
    for (std::size_t j = 0; j < kEosCount && bad == kEosCount; ++j)
      if (!std::isfinite(from[j])) bad = j;
    if (bad != kEosCount) {
      record(out, i, bad);
      continue;
    }
    double* to = sve + i * nxe;
    for (std::size_t j = 0; j < kEosCount; ++j) to[j] = from[j];
  }
  return out;
}

BlockOutcome store_block(std::size_t nblk, std::size_t nx, const double* rho, const double* S,
                         double* sv) {
  BlockOutcome out;
  for (std::size_t i = 0; i < nblk; ++i) {
    if (!(std::isfinite(rho[i]) && rho[i] > 0.0)) {
      record(out, i, ce::kRhoOld);
      continue;
    }
    if (!std::isfinite(S[i])) {
      record(out, i, ce::kSOld);
      continue;
    }
    sv[i * nx + ce::kRhoOld] = rho[i];
    sv[i * nx + ce::kSOld] = S[i];
  }
  return out;
}

}  // namespace ver::isv
