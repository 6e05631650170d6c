#include "abi/block.hpp"

#include <fmt/format.h>

#include "abi/messages.hpp"
#include "abi/ver_abi.h"

namespace ver::abi {

bool check_block(const char* iam, const int* nblk, const int* nx, int min_nx,
                 std::string_view nx_name) {
  if (nblk == nullptr || nx == nullptr) {
    fatal(iam, fmt::format("NBLK or {} is a null pointer", nx_name));
    return false;
  }
  if (*nblk <= 0) {
    fatal(iam, fmt::format("NBLK = {}: the number of cells must be at least 1", *nblk));
    return false;
  }
  if (*nx < min_nx) {
    fatal(iam,
          fmt::format("{} = {}: the leading dimension must be at least {}", nx_name, *nx, min_nx));
    return false;
  }
  return true;
}

int report_layout(const char* iam, const LayoutProblem& p) {
  fatal(iam, fmt::format("{} ({}({}) = {}); call UINCHK after UINEP and pass UI, GC and DC back "
                         "unchanged",
                         p.what, p.array, p.slot, p.value));
  return VER_ERR_LAYOUT;
}

}  // namespace ver::abi
