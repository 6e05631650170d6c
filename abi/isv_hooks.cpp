// Extra-variable requests: UINISV (the 15 CE variables) and EOSVEK (the 13 EOS variables),
// MIG style: NX, names and plot keys joined by '|', RINIT, RDIM(7,NX), IADVCT, ITYPE.
#include <fmt/format.h>

#include <array>
#include <span>
#include <string>

#include "abi/constants.hpp"
#include "abi/fstring.hpp"
#include "abi/guard.hpp"
#include "abi/messages.hpp"
#include "abi/ver_abi.h"
#include "isv/layout.hpp"

namespace {

using ver::abi::at;
using ver::isv::Variable;

struct Request {
  int* nx;
  char* namea;
  char* keya;
  double* rinit;
  double* rdim;
  int* iadvct;
  int* itype;
  ver_strlen namea_len;
  ver_strlen keya_len;
};

bool null_pointers(const Request& r) {
  return r.nx == nullptr || r.namea == nullptr || r.keya == nullptr || r.rinit == nullptr ||
         r.rdim == nullptr || r.iadvct == nullptr || r.itype == nullptr;
}

/// Writes the request; nothing at all when a CHARACTER output is too short.
int answer(const char* iam, std::span<const Variable> vars, std::span<const double> initial,
           const Request& r) {
  const std::string names = ver::isv::joined_names(vars);
  const std::string keys = ver::isv::joined_keys(vars);
  if (names.size() > r.namea_len || keys.size() > r.keya_len) {
    ver::abi::fatal(iam, fmt::format("NAMEA has {} characters and needs {}; KEYA has {} and needs "
                                     "{}: nothing was written",
                                     r.namea_len, names.size(), r.keya_len, keys.size()));
    return VER_ERR_BUFFER;
  }
  ver::abi::output_string(names, r.namea, r.namea_len);
  ver::abi::output_string(keys, r.keya, r.keya_len);
  for (std::size_t j = 0; j < vars.size(); ++j) {
    r.rinit[j] = initial[j];
    const auto dims = ver::isv::rdim(vars[j]);
    for (std::size_t k = 0; k < dims.size(); ++k) r.rdim[j * dims.size() + k] = dims[k];
    r.iadvct[j] = static_cast<int>(vars[j].advection);
    r.itype[j] = vars[j].type;
  }
  *r.nx = static_cast<int>(vars.size());
  return VER_OK;
}

int uinisv(const double* ui, const double* gc, const double* dc, const Request& r) {
  if (ui == nullptr || gc == nullptr || dc == nullptr || null_pointers(r)) {
    ver::abi::fatal("UINISV", "a null pointer was passed");
    return VER_ERR_ARGUMENT;
  }
  ver::abi::Rebuilt rebuilt;
  ver::abi::LayoutProblem p;
  if (!ver::abi::rebuild(ui, gc, dc, rebuilt, p)) {
    ver::abi::fatal("UINISV", fmt::format("{} ({}({}) = {}); call UINCHK first", p.what, p.array,
                                          p.slot, p.value));
    return VER_ERR_LAYOUT;
  }
  const ver::Material& m = rebuilt.material;
  const auto initial = ver::isv::ce_initial(m.input[ver::Key::RHO], m.dc.c_init, m.dc.theta_init);
  return answer("UINISV", ver::isv::ce_variables(), initial, r);
}

int eosvek(const double* ec, const Request& r) {
  if (ec == nullptr || null_pointers(r)) {
    ver::abi::fatal("EOSVEK", "a null pointer was passed");
    return VER_ERR_ARGUMENT;
  }
  ver::abi::LayoutProblem p;
  if (!ver::abi::ec_filled(ec, p)) {
    ver::abi::fatal("EOSVEK",
                    fmt::format("{} (EC({}) = {}); call EOSVEI first", p.what, p.slot, p.value));
    return VER_ERR_LAYOUT;
  }
  const auto initial = ver::isv::eos_initial(ec[at(VER_EC_C_INIT)], ec[at(VER_EC_THETA_INIT)]);
  return answer("EOSVEK", ver::isv::eos_variables(), initial, r);
}

}  // namespace

extern "C" {

void uinisv_(const double* ui, const double* gc, const double* dc, int* nx, char* namea, char* keya,
             double* rinit, double* rdim, int* iadvct, int* itype, int* ierr, ver_strlen namea_len,
             ver_strlen keya_len) {
  const Request r{nx, namea, keya, rinit, rdim, iadvct, itype, namea_len, keya_len};
  ver::abi::guarded("UINISV", ierr, [&] { return uinisv(ui, gc, dc, r); });
}

void eosvek_(const double* ec, int* nx, char* namea, char* keya, double* rinit, double* rdim,
             int* iadvct, int* itype, int* ierr, ver_strlen namea_len, ver_strlen keya_len) {
  const Request r{nx, namea, keya, rinit, rdim, iadvct, itype, namea_len, keya_len};
  ver::abi::guarded("EOSVEK", ierr, [&] { return eosvek(ec, r); });
}

}  // extern "C"
