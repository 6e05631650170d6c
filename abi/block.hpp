// Shared pieces of the block entry points: argument checks, the layout-problem message and
// the record of failed cells (the message is formatted once, after the per-cell loop).
#pragma once

#include <cstddef>
#include <string_view>

#include "abi/constants.hpp"

namespace ver::abi {

/// The first failed cell of a block and how many failed.
struct BlockFailures {
  std::size_t count = 0;
  std::size_t cell = 0;  // 0-based
  int status = 0;
  void record(std::size_t i, int s) {
    if (count++ == 0) {
      cell = i;
      status = s;
    }
  }
};

/// Checks NBLK > 0 and the leading dimension `nx` >= `min_nx` (`nx_name` for the message);
/// reports through FATERR and returns false when they are wrong.
bool check_block(const char* iam, const int* nblk, const int* nx, int min_nx,
                 std::string_view nx_name);

/// FATERR message for a failed rebuild; returns VER_ERR_LAYOUT.
int report_layout(const char* iam, const LayoutProblem& p);

}  // namespace ver::abi
