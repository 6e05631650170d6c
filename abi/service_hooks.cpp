// Service entry points: VERABI (version and sizes), VERREG (message routines), VERDES
// (description of an error code).
#include <fmt/format.h>

#include <string>

#include "abi/codes.hpp"
#include "abi/fstring.hpp"
#include "abi/guard.hpp"
#include "abi/messages.hpp"
#include "abi/ver_abi.h"

extern "C" {

void verabi_(int* version, int* nui, int* ngc, int* ndc, int* nec, int* nxce, int* nxeos,
             int* ierr) {
  ver::abi::guarded("VERABI", ierr, [&] {
    int* const out[] = {version, nui, ngc, ndc, nec, nxce, nxeos};
    for (int* q : out)
      if (q == nullptr) {
        ver::abi::fatal("VERABI", "a null pointer was passed");
        return static_cast<int>(VER_ERR_ARGUMENT);
      }
    *version = VER_ABI_VERSION;
    *nui = VER_NUI;
    *ngc = VER_NGC;
    *ndc = VER_NDC;
    *nec = VER_NEC;
    *nxce = VER_NX_CE;
    *nxeos = VER_NX_EOS;
    return static_cast<int>(VER_OK);
  });
}

void verreg_(ver_logmes_fn logmes, ver_bombed_fn bombed, ver_faterr_fn faterr, int* ierr) {
  ver::abi::guarded("VERREG", ierr, [&] {
    ver::abi::set_messengers(logmes, bombed, faterr);
    return static_cast<int>(VER_OK);
  });
}

void verdes_(const int* code, char* text, int* ierr, ver_strlen text_len) {
  ver::abi::guarded("VERDES", ierr, [&] {
    if (code == nullptr || (text == nullptr && text_len != 0)) {
      ver::abi::fatal("VERDES", "CODE or TEXT is a null pointer");
      return static_cast<int>(VER_ERR_ARGUMENT);
    }
    const char* what = ver::abi::describe_error(*code);
    if (what == nullptr) {
      ver::abi::output_truncated(fmt::format("unknown error code {}", *code), text, text_len);
      return static_cast<int>(VER_ERR_ARGUMENT);
    }
    ver::abi::output_truncated(what, text, text_len);
    return static_cast<int>(VER_OK);
  });
}

}  // extern "C"
