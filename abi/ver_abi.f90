! ver_abi.f90 - Fortran 2008 interfaces to the VER Fortran-ABI hooks (abi/ver_abi.h).
!
! USE ver_abi gives a host:
!   - every named index, size and code of ver_abi.h as an INTEGER(c_int) PARAMETER with the
!     same name and value (1-based indices, as in Fortran);
!   - BIND(C) interfaces for the routines without CHARACTER arguments, under their own names
!     (VERABI, VERREG, EOSVEI, UINCHK, VERDRV, VERSWP, VERSTO, EOSVEV, EOSVES), so that the
!     compiler checks every argument;
!   - module procedures UINEP, UINISV, EOSVEK, VERDES taking CHARACTER(*) arguments, which
!     call the C entry points with the hidden lengths made explicit (VER_UINEP_C etc.).
! A host that does not use this module calls the same routines through implicit interfaces
! (CALL UINEP(FILE, NAME, UI, IERR)); the compiler then appends the hidden lengths itself.
! Units, array layouts, the error and threading contracts and every assumption about the
! host are documented in ver_abi.h and docs/abi.md. Compile this file with the host.
module ver_abi
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_char, c_size_t
  implicit none

  real(c_double), parameter :: VER_LAYOUT_TAG = 100001.0_c_double

  ! ---- Version and array sizes
  integer(c_int), parameter :: VER_ABI_VERSION = 1
  integer(c_int), parameter :: VER_NUI = 33
  integer(c_int), parameter :: VER_NGC = 7
  integer(c_int), parameter :: VER_NDC = 34
  integer(c_int), parameter :: VER_NEC = 6
  integer(c_int), parameter :: VER_NX_CE = 15
  integer(c_int), parameter :: VER_NX_EOS = 13
  integer(c_int), parameter :: VER_NRDIM = 7
  integer(c_int), parameter :: VER_NIT_ROWS = 3

  ! ---- UI(33): the VP_data row as read (model input units)
  integer(c_int), parameter :: VER_UI_RHO = 1
  integer(c_int), parameter :: VER_UI_C0G = 2
  integer(c_int), parameter :: VER_UI_GAMG = 3
  integer(c_int), parameter :: VER_UI_RHOS = 4
  integer(c_int), parameter :: VER_UI_C0S = 5
  integer(c_int), parameter :: VER_UI_B0S = 6
  integer(c_int), parameter :: VER_UI_ALF = 7
  integer(c_int), parameter :: VER_UI_BET = 8
  integer(c_int), parameter :: VER_UI_GAMS = 9
  integer(c_int), parameter :: VER_UI_CVS = 10
  integer(c_int), parameter :: VER_UI_PRS0 = 11
  integer(c_int), parameter :: VER_UI_LGEP1 = 12
  integer(c_int), parameter :: VER_UI_LGEP2 = 13
  integer(c_int), parameter :: VER_UI_Y1C = 14
  integer(c_int), parameter :: VER_UI_Y2C = 15
  integer(c_int), parameter :: VER_UI_Y1T = 16
  integer(c_int), parameter :: VER_UI_Y2T = 17
  integer(c_int), parameter :: VER_UI_AN2 = 18
  integer(c_int), parameter :: VER_UI_AM2 = 19
  integer(c_int), parameter :: VER_UI_TET00 = 20
  integer(c_int), parameter :: VER_UI_PCR = 21
  integer(c_int), parameter :: VER_UI_ANCR = 22
  integer(c_int), parameter :: VER_UI_PSI00 = 23
  integer(c_int), parameter :: VER_UI_D0 = 24
  integer(c_int), parameter :: VER_UI_AKG = 25
  integer(c_int), parameter :: VER_UI_AKS = 26
  integer(c_int), parameter :: VER_UI_AHTS = 27
  integer(c_int), parameter :: VER_UI_STRENGTH = 28
  integer(c_int), parameter :: VER_UI_HEATX = 29
  integer(c_int), parameter :: VER_UI_COMPACT = 30
  integer(c_int), parameter :: VER_UI_YFIT = 31
  integer(c_int), parameter :: VER_UI_NTOL = 32
  integer(c_int), parameter :: VER_UI_NMAXIT = 33

  ! ---- GC(7): global constants (host units)
  integer(c_int), parameter :: VER_GC_LAYOUT = 1
  integer(c_int), parameter :: VER_GC_P0 = 2
  integer(c_int), parameter :: VER_GC_T0 = 3
  integer(c_int), parameter :: VER_GC_UNIT_LENGTH = 4
  integer(c_int), parameter :: VER_GC_UNIT_MASS = 5
  integer(c_int), parameter :: VER_GC_UNIT_TIME = 6
  integer(c_int), parameter :: VER_GC_UNIT_TEMPERATURE = 7

  ! ---- DC(34): derived constants (host units; 21..34 private)
  integer(c_int), parameter :: VER_DC_LAYOUT = 1
  integer(c_int), parameter :: VER_DC_CHECKSUM = 2
  integer(c_int), parameter :: VER_DC_RHO0 = 3
  integer(c_int), parameter :: VER_DC_RHO0G = 4
  integer(c_int), parameter :: VER_DC_RHO0S = 5
  integer(c_int), parameter :: VER_DC_CVG = 6
  integer(c_int), parameter :: VER_DC_CVS = 7
  integer(c_int), parameter :: VER_DC_C_INIT = 8
  integer(c_int), parameter :: VER_DC_THETA_INIT = 9
  integer(c_int), parameter :: VER_DC_BULK = 10
  integer(c_int), parameter :: VER_DC_SHEAR = 11
  integer(c_int), parameter :: VER_DC_POISSON = 12
  integer(c_int), parameter :: VER_DC_EDOT1 = 13
  integer(c_int), parameter :: VER_DC_EDOT2 = 14
  integer(c_int), parameter :: VER_DC_TAU0_C = 15
  integer(c_int), parameter :: VER_DC_D0_C = 16
  integer(c_int), parameter :: VER_DC_TAU0_T = 17
  integer(c_int), parameter :: VER_DC_D0_T = 18
  integer(c_int), parameter :: VER_DC_FIT_FORM = 19
  integer(c_int), parameter :: VER_DC_CS_INIT = 20
  integer(c_int), parameter :: VER_DC_PRIVATE = 21

  ! ---- EC(6): EOS deck constants R0, T0, CV (g/cm3)
  integer(c_int), parameter :: VER_EC_LAYOUT = 1
  integer(c_int), parameter :: VER_EC_R0 = 2
  integer(c_int), parameter :: VER_EC_T0 = 3
  integer(c_int), parameter :: VER_EC_CV = 4
  integer(c_int), parameter :: VER_EC_THETA_INIT = 5
  integer(c_int), parameter :: VER_EC_C_INIT = 6

  ! ---- CE extra variables: rows of SV
  integer(c_int), parameter :: VER_CE_E11 = 1
  integer(c_int), parameter :: VER_CE_E22 = 2
  integer(c_int), parameter :: VER_CE_E12 = 3
  integer(c_int), parameter :: VER_CE_E23 = 4
  integer(c_int), parameter :: VER_CE_E31 = 5
  integer(c_int), parameter :: VER_CE_CMS = 6
  integer(c_int), parameter :: VER_CE_TET = 7
  integer(c_int), parameter :: VER_CE_XI = 8
  integer(c_int), parameter :: VER_CE_LM11 = 9
  integer(c_int), parameter :: VER_CE_LM22 = 10
  integer(c_int), parameter :: VER_CE_LM12 = 11
  integer(c_int), parameter :: VER_CE_LM23 = 12
  integer(c_int), parameter :: VER_CE_LM31 = 13
  integer(c_int), parameter :: VER_CE_RHOO = 14
  integer(c_int), parameter :: VER_CE_ENT = 15

  ! ---- EOS extra variables: rows of SVE
  integer(c_int), parameter :: VER_EOS_ER11 = 1
  integer(c_int), parameter :: VER_EOS_ER22 = 2
  integer(c_int), parameter :: VER_EOS_ER12 = 3
  integer(c_int), parameter :: VER_EOS_ER23 = 4
  integer(c_int), parameter :: VER_EOS_ER31 = 5
  integer(c_int), parameter :: VER_EOS_CRMS = 6
  integer(c_int), parameter :: VER_EOS_RTET = 7
  integer(c_int), parameter :: VER_EOS_XIR = 8
  integer(c_int), parameter :: VER_EOS_LMR11 = 9
  integer(c_int), parameter :: VER_EOS_LMR22 = 10
  integer(c_int), parameter :: VER_EOS_LMR12 = 11
  integer(c_int), parameter :: VER_EOS_LMR23 = 12
  integer(c_int), parameter :: VER_EOS_LMR31 = 13

  ! ---- Component orders: full tensor (6) and deviator (5)
  integer(c_int), parameter :: VER_T6_11 = 1
  integer(c_int), parameter :: VER_T6_22 = 2
  integer(c_int), parameter :: VER_T6_33 = 3
  integer(c_int), parameter :: VER_T6_12 = 4
  integer(c_int), parameter :: VER_T6_23 = 5
  integer(c_int), parameter :: VER_T6_31 = 6
  integer(c_int), parameter :: VER_D5_11 = 1
  integer(c_int), parameter :: VER_D5_22 = 2
  integer(c_int), parameter :: VER_D5_12 = 3
  integer(c_int), parameter :: VER_D5_23 = 4
  integer(c_int), parameter :: VER_D5_31 = 5

  ! ---- IADVCT and ITYPE codes
  integer(c_int), parameter :: VER_ADVECT_MASS = 0
  integer(c_int), parameter :: VER_ADVECT_VOLUME = 1
  integer(c_int), parameter :: VER_ADVECT_NONE = 2
  integer(c_int), parameter :: VER_ITYPE_SCALAR = 1
  integer(c_int), parameter :: VER_ITYPE_SYM6_FIRST = 6
  integer(c_int), parameter :: VER_ITYPE_SYM6_NEXT = -6
  integer(c_int), parameter :: VER_ITYPE_DEV5_FIRST = 5
  integer(c_int), parameter :: VER_ITYPE_DEV5_NEXT = -5

  ! ---- Rows of NIT(3,NBLK) of VERDRV
  integer(c_int), parameter :: VER_NIT_COMPACTION = 1
  integer(c_int), parameter :: VER_NIT_HEAT = 2
  integer(c_int), parameter :: VER_NIT_STRENGTH = 3

  ! ---- Error codes (IERR)
  integer(c_int), parameter :: VER_OK = 0
  integer(c_int), parameter :: VER_ERR_ARGUMENT = 1
  integer(c_int), parameter :: VER_ERR_INPUT = 2
  integer(c_int), parameter :: VER_ERR_UNKNOWN_MATERIAL = 3
  integer(c_int), parameter :: VER_ERR_DECK_MISMATCH = 4
  integer(c_int), parameter :: VER_ERR_LAYOUT = 5
  integer(c_int), parameter :: VER_ERR_BUFFER = 6
  integer(c_int), parameter :: VER_ERR_STATE = 7
  integer(c_int), parameter :: VER_ERR_EOS_RANGE = 8
  integer(c_int), parameter :: VER_ERR_NO_CONVERGENCE = 9
  integer(c_int), parameter :: VER_ERR_NONFINITE = 10
  integer(c_int), parameter :: VER_ERR_INTERNAL = 99

  ! ---- Per-cell status codes (IST)
  integer(c_int), parameter :: VER_CELL_OK = 0
  integer(c_int), parameter :: VER_CELL_BAD_INPUT = 1
  integer(c_int), parameter :: VER_CELL_NONFINITE = 90
  integer(c_int), parameter :: VER_EOS_CELL_FRACTION = 2
  integer(c_int), parameter :: VER_EOS_CELL_COLD_CURVE = 3
  integer(c_int), parameter :: VER_EOS_CELL_NO_CONVERGENCE = 4
  integer(c_int), parameter :: VER_EOS_CELL_IMAGINARY_CS = 5
  integer(c_int), parameter :: VER_EOS_CELL_OUT_OF_RANGE = 7
  integer(c_int), parameter :: VER_DRV_CELL_EOS_FAILURE = 2
  integer(c_int), parameter :: VER_DRV_CELL_NO_CONVERGENCE = 3

  ! ---- Message routines registered with VERREG (MIG LOGMES/BOMBED and FATERR) -----------
  ! A routine with a CHARACTER(*) argument compiled by gfortran or ifort has exactly this
  ! calling sequence; written in Fortran 2008 it reads as below.
  abstract interface
    subroutine ver_message_proc(msg, msg_len) bind(C)
      import :: c_char, c_size_t
      character(kind=c_char), intent(in) :: msg(*)
      integer(c_size_t), value :: msg_len
    end subroutine ver_message_proc
    subroutine ver_faterr_proc(iam, msg, iam_len, msg_len) bind(C)
      import :: c_char, c_size_t
      character(kind=c_char), intent(in) :: iam(*), msg(*)
      integer(c_size_t), value :: iam_len, msg_len
    end subroutine ver_faterr_proc
  end interface

  interface
    subroutine verabi(version, nui, ngc, ndc, nec, nxce, nxeos, ierr) bind(C, name="verabi_")
      import :: c_int
      integer(c_int), intent(out) :: version, nui, ngc, ndc, nec, nxce, nxeos, ierr
    end subroutine verabi

    subroutine verreg(logmes, bombed, faterr, ierr) bind(C, name="verreg_")
      import :: c_int, ver_message_proc, ver_faterr_proc
      procedure(ver_message_proc) :: logmes, bombed
      procedure(ver_faterr_proc) :: faterr
      integer(c_int), intent(out) :: ierr
    end subroutine verreg

    subroutine ver_verdes_c(code, text, ierr, text_len) bind(C, name="verdes_")
      import :: c_int, c_char, c_size_t
      integer(c_int), intent(in) :: code
      character(kind=c_char), intent(inout) :: text(*)
      integer(c_int), intent(out) :: ierr
      integer(c_size_t), value :: text_len
    end subroutine ver_verdes_c

    subroutine eosvei(r0, t0, cv, ec, ierr) bind(C, name="eosvei_")
      import :: c_int, c_double
      real(c_double), intent(in) :: r0, t0, cv
      real(c_double), intent(inout) :: ec(*)
      integer(c_int), intent(out) :: ierr
    end subroutine eosvei

    subroutine ver_eosvek_c(ec, nx, namea, keya, rinit, rdim, iadvct, itype, ierr, &
                            namea_len, keya_len) bind(C, name="eosvek_")
      import :: c_int, c_double, c_char, c_size_t
      real(c_double), intent(in) :: ec(*)
      integer(c_int), intent(inout) :: nx
      character(kind=c_char), intent(inout) :: namea(*), keya(*)
      real(c_double), intent(inout) :: rinit(*), rdim(7, *)
      integer(c_int), intent(inout) :: iadvct(*), itype(*)
      integer(c_int), intent(out) :: ierr
      integer(c_size_t), value :: namea_len, keya_len
    end subroutine ver_eosvek_c

    subroutine ver_uinep_c(file, name, ui, ierr, file_len, name_len) bind(C, name="uinep_")
      import :: c_int, c_double, c_char, c_size_t
      character(kind=c_char), intent(in) :: file(*), name(*)
      real(c_double), intent(inout) :: ui(*)
      integer(c_int), intent(out) :: ierr
      integer(c_size_t), value :: file_len, name_len
    end subroutine ver_uinep_c

    subroutine uinchk(ui, gc, dc, ec, ierr) bind(C, name="uinchk_")
      import :: c_int, c_double
      real(c_double), intent(in) :: ui(*)
      real(c_double), intent(inout) :: gc(*), dc(*), ec(*)
      integer(c_int), intent(out) :: ierr
    end subroutine uinchk

    subroutine ver_uinisv_c(ui, gc, dc, nx, namea, keya, rinit, rdim, iadvct, itype, ierr, &
                            namea_len, keya_len) bind(C, name="uinisv_")
      import :: c_int, c_double, c_char, c_size_t
      real(c_double), intent(in) :: ui(*), gc(*), dc(*)
      integer(c_int), intent(inout) :: nx
      character(kind=c_char), intent(inout) :: namea(*), keya(*)
      real(c_double), intent(inout) :: rinit(*), rdim(7, *)
      integer(c_int), intent(inout) :: iadvct(*), itype(*)
      integer(c_int), intent(out) :: ierr
      integer(c_size_t), value :: namea_len, keya_len
    end subroutine ver_uinisv_c

    subroutine verdrv(nblk, nx, dt, ui, gc, dc, rho, p, d, sig, sv, usm, ist, nit, ierr) &
        bind(C, name="verdrv_")
      import :: c_int, c_double
      integer(c_int), intent(in) :: nblk, nx
      real(c_double), intent(in) :: dt, ui(*), gc(*), dc(*), rho(nblk), p(nblk), d(6, nblk)
      real(c_double), intent(inout) :: sig(6, nblk), sv(nx, nblk), usm(nblk)
      integer(c_int), intent(inout) :: ist(nblk), nit(3, nblk)
      integer(c_int), intent(out) :: ierr
    end subroutine verdrv

    subroutine verswp(nblk, nx, sv, nxe, sve, ierr) bind(C, name="verswp_")
      import :: c_int, c_double
      integer(c_int), intent(in) :: nblk, nx, nxe
      real(c_double), intent(in) :: sv(nx, nblk)
      real(c_double), intent(inout) :: sve(nxe, nblk)
      integer(c_int), intent(out) :: ierr
    end subroutine verswp

    subroutine versto(nblk, nx, rho, s, sv, ierr) bind(C, name="versto_")
      import :: c_int, c_double
      integer(c_int), intent(in) :: nblk, nx
      real(c_double), intent(in) :: rho(nblk), s(nblk)
      real(c_double), intent(inout) :: sv(nx, nblk)
      integer(c_int), intent(out) :: ierr
    end subroutine versto

    subroutine eosvev(nblk, ui, gc, dc, nxe, sve, rho, e, p, t, cs, dpdr, dpdt, dedr, dedt, &
                      s, ist, nit, ierr) bind(C, name="eosvev_")
      import :: c_int, c_double
      integer(c_int), intent(in) :: nblk, nxe
      real(c_double), intent(in) :: ui(*), gc(*), dc(*), sve(nxe, nblk), rho(nblk), e(nblk)
      real(c_double), intent(inout) :: p(nblk), t(nblk), cs(nblk), dpdr(nblk), dpdt(nblk), &
                                       dedr(nblk), dedt(nblk), s(nblk)
      integer(c_int), intent(inout) :: ist(nblk), nit(nblk)
      integer(c_int), intent(out) :: ierr
    end subroutine eosvev

    subroutine eosves(nblk, ui, gc, dc, nxe, sve, rho, t, p, e, cs, dpdr, dpdt, dedr, dedt, &
                      s, ist, nit, ierr) bind(C, name="eosves_")
      import :: c_int, c_double
      integer(c_int), intent(in) :: nblk, nxe
      real(c_double), intent(in) :: ui(*), gc(*), dc(*), sve(nxe, nblk), rho(nblk), t(nblk)
      real(c_double), intent(inout) :: p(nblk), e(nblk), cs(nblk), dpdr(nblk), dpdt(nblk), &
                                       dedr(nblk), dedt(nblk), s(nblk)
      integer(c_int), intent(inout) :: ist(nblk), nit(nblk)
      integer(c_int), intent(out) :: ierr
    end subroutine eosves
  end interface

contains

  !> UINEP(FILE, NAME, UI, IERR): the VP_data row NAME of file FILE into UI(VER_NUI).
  subroutine uinep(file, name, ui, ierr)
    character(len=*), intent(in) :: file, name
    real(c_double), intent(inout) :: ui(*)
    integer(c_int), intent(out) :: ierr
    call ver_uinep_c(file, name, ui, ierr, len(file, kind=c_size_t), len(name, kind=c_size_t))
  end subroutine uinep

  !> UINISV(UI, GC, DC, NX, NAMEA, KEYA, RINIT, RDIM, IADVCT, ITYPE, IERR): the 15 CE
  !> extra variables.
  subroutine uinisv(ui, gc, dc, nx, namea, keya, rinit, rdim, iadvct, itype, ierr)
    real(c_double), intent(in) :: ui(*), gc(*), dc(*)
    integer(c_int), intent(inout) :: nx
    character(len=*), intent(inout) :: namea, keya
    real(c_double), intent(inout) :: rinit(*), rdim(7, *)
    integer(c_int), intent(inout) :: iadvct(*), itype(*)
    integer(c_int), intent(out) :: ierr
    call ver_uinisv_c(ui, gc, dc, nx, namea, keya, rinit, rdim, iadvct, itype, ierr, &
                      len(namea, kind=c_size_t), len(keya, kind=c_size_t))
  end subroutine uinisv

  !> EOSVEK(EC, NX, NAMEA, KEYA, RINIT, RDIM, IADVCT, ITYPE, IERR): the 13 EOS extra
  !> variables.
  subroutine eosvek(ec, nx, namea, keya, rinit, rdim, iadvct, itype, ierr)
    real(c_double), intent(in) :: ec(*)
    integer(c_int), intent(inout) :: nx
    character(len=*), intent(inout) :: namea, keya
    real(c_double), intent(inout) :: rinit(*), rdim(7, *)
    integer(c_int), intent(inout) :: iadvct(*), itype(*)
    integer(c_int), intent(out) :: ierr
    call ver_eosvek_c(ec, nx, namea, keya, rinit, rdim, iadvct, itype, ierr, &
                      len(namea, kind=c_size_t), len(keya, kind=c_size_t))
  end subroutine eosvek

  !> VERDES(CODE, TEXT, IERR): the description of error code CODE into TEXT.
  subroutine verdes(code, text, ierr)
    integer(c_int), intent(in) :: code
    character(len=*), intent(inout) :: text
    integer(c_int), intent(out) :: ierr
    call ver_verdes_c(code, text, ierr, len(text, kind=c_size_t))
  end subroutine verdes

end module ver_abi
