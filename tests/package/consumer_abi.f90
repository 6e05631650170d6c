! A Fortran host of the installed package: compiles the installed ver_abi.f90 module, reads
! the report's deck and evaluates the EOS at the reference state.
program consumer_abi_fortran
  use, intrinsic :: iso_c_binding
  use ver_abi
  implicit none
  character(len=1024) :: path
  real(c_double) :: ui(VER_NUI), gc(VER_NGC), dc(VER_NDC), ec(VER_NEC), sve(VER_NX_EOS, 1)
  real(c_double) :: rho(1), e(1), p(1), t(1), cs(1), dpdr(1), dpdt(1), dedr(1), dedt(1), s(1)
  integer(c_int) :: ist(1), nit(1), ierr
  call get_command_argument(1, path)
  call eosvei(0.4_c_double, 0.00121107266_c_double, 2.65_c_double, ec, ierr)
  if (ierr /= VER_OK) error stop 1
  call uinep(trim(path), 'SAND', ui, ierr)
  if (ierr /= VER_OK) error stop 1
  call uinchk(ui, gc, dc, ec, ierr)
  if (ierr /= VER_OK) error stop 1
  sve = 0.0_c_double
  sve(VER_EOS_CRMS, 1) = dc(VER_DC_C_INIT)
  sve(VER_EOS_RTET, 1) = dc(VER_DC_THETA_INIT)
  rho = 0.4_c_double
  e = 0.0_c_double
  call eosvev(1, ui, gc, dc, VER_NX_EOS, sve, rho, e, p, t, cs, dpdr, dpdt, dedr, dedt, s, &
              ist, nit, ierr)
  write (*, '(a, es20.12, a)') ' Fortran ABI consumer: p = ', p(1), ' dyn/cm2'
  if (ierr /= VER_OK .or. abs(p(1) / 1.0e6_c_double - 1.0_c_double) > 1.0e-9_c_double) error stop 1
end program consumer_abi_fortran
