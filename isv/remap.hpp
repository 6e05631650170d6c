// The two block operations of the remap step (docs/model.md section 3, "EREB"): the swap of the 13
// advected thermodynamic CE values into the EOS copy (the report's VERSWP), and the
// post-EOS store of rho and S (RHOO, ENT) for the next cycle. Host units, column-major
// blocks; a cell whose inputs are invalid is skipped (its outputs untouched).
#pragma once

#include <cstddef>

namespace ver::isv {

/// Outcome of a block operation: how many cells were skipped and the first of them.
struct BlockOutcome {
  std::size_t failed = 0;
  std::size_t first = 0;       // 0-based index of the first skipped cell
  std::size_t first_slot = 0;  // 0-based row of its first offending value
};

/// sve(0:12, i) = sv(0:12, i) for each cell whose 13 values are finite.
BlockOutcome swap_block(std::size_t nblk, std::size_t nx, const double* sv, std::size_t nxe,
                        double* sve);

/// sv(RHOO, i) = rho(i), sv(ENT, i) = S(i) for each cell with finite S and finite rho > 0.
BlockOutcome store_block(std::size_t nblk, std::size_t nx, const double* rho, const double* S,
                         double* sv);

}  // namespace ver::isv
