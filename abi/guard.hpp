// The boundary of every extern "C" entry point: runs the body, turns every exception into
// VER_ERR_INTERNAL with a FATERR message, and stores the code in the caller's IERR.
#pragma once

#include <exception>
#include <new>

#include "abi/messages.hpp"
#include "abi/ver_abi.h"

namespace ver::abi {

/// `body` returns the error code; `iam` names the entry point in messages (e.g. "UINCHK").
template <class Body>
void guarded(const char* iam, int* ierr, Body&& body) noexcept {
  if (ierr == nullptr) {
    fatal(iam, "IERR is a null pointer; nothing was done");
    return;
  }
  int code = VER_ERR_INTERNAL;
  try {
    code = body();
  } catch (const std::bad_alloc&) {
    fatal(iam, "internal error: out of memory");
  } catch (const std::exception& e) {
    fatal(iam, e.what());
  } catch (...) {
    fatal(iam, "internal error: unknown exception");
  }
  *ierr = code;
}

}  // namespace ver::abi
