/* A C host of the installed package: the ABI header compiles as C and the entry points link
 * from libver; the report's deck is read and the EOS evaluated at the reference state. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "abi/ver_abi.h"

int main(int argc, char** argv) {
  double ui[VER_NUI], gc[VER_NGC], dc[VER_NDC], ec[VER_NEC];
  double sve[VER_NX_EOS] = {0.0};
  double rho = 0.4, e = 0.0, p, t, cs, dpdr, dpdt, dedr, dedt, s;
  const double r0 = 0.4, t0 = 0.00121107266, cv = 2.65;
  int ist, nit, ierr, n = 1, nxe = VER_NX_EOS;
  if (argc != 2) {
    fprintf(stderr, "usage: consumer_abi VP_DATA\n");
    return 2;
  }
  eosvei_(&r0, &t0, &cv, ec, &ierr);
  if (ierr != VER_OK) return 1;
  uinep_(argv[1], "SAND", ui, &ierr, strlen(argv[1]), 4);
  if (ierr != VER_OK) return 1;
  uinchk_(ui, gc, dc, ec, &ierr);
  if (ierr != VER_OK) return 1;
  sve[VER_EOS_CRMS - 1] = dc[VER_DC_C_INIT - 1];
  sve[VER_EOS_RTET - 1] = dc[VER_DC_THETA_INIT - 1];
  eosvev_(&n, ui, gc, dc, &nxe, sve, &rho, &e, &p, &t, &cs, &dpdr, &dpdt, &dedr, &dedt, &s, &ist,
          &nit, &ierr);
  printf("C ABI consumer: p = %.12g dyn/cm2, T = %.12g eV, cs = %.6g cm/s\n", p, t, cs);
  return ierr == VER_OK && fabs(p / 1e6 - 1.0) < 1e-9 && fabs(t * 11604.51812 / 293.0 - 1.0) < 1e-12
             ? 0
             : 1;
}
