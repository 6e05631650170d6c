#include "driver_stub/hydro/cycle/state.hpp"

namespace ver::hydro {

void MaterialField::resize(int cells, int n_extra) {
  const auto n = static_cast<std::size_t>(cells);
  for (auto* a : {&vol, &mass, &rho, &e, &p, &T, &cs, &usm}) a->assign(n, 0.0);
  s.assign(6 * n, 0.0);
  nxv = n_extra;
  xv.assign(static_cast<std::size_t>(n_extra) * n, 0.0);
}

}  // namespace ver::hydro
