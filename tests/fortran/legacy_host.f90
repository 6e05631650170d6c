! The call path of a legacy (CTH-era) host: no USE of the ver_abi module, implicit
! interfaces, CHARACTER(*) message routines. The compiler appends the hidden lengths of the
! CHARACTER arguments itself; this checks that the C side reads them as documented.
module legacy_count
  implicit none
  integer :: nlegacy = 0  ! messages received by the legacy routines
end module legacy_count

subroutine legacy_logmes(msg)
  use legacy_count, only: nlegacy
  implicit none
  character(len=*), intent(in) :: msg
  nlegacy = nlegacy + 1
  write (*, '(a, a)') ' legacy LOGMES: ', msg
end subroutine legacy_logmes

subroutine legacy_bombed(msg)
  use legacy_count, only: nlegacy
  implicit none
  character(len=*), intent(in) :: msg
  nlegacy = nlegacy + 1
  write (*, '(a, a)') ' legacy BOMBED: ', msg
end subroutine legacy_bombed

subroutine legacy_faterr(iam, msg)
  use legacy_count, only: nlegacy
  implicit none
  character(len=*), intent(in) :: iam, msg
  nlegacy = nlegacy + 1
  write (*, '(a, a, a, a)') ' legacy FATERR: ', iam, ': ', msg
end subroutine legacy_faterr

!> Returns the number of failed checks.
subroutine legacy_checks(path, nfail)
  use legacy_count, only: nlegacy
  implicit none
  character(len=*), intent(in) :: path
  integer, intent(out) :: nfail
  external :: legacy_logmes, legacy_bombed, legacy_faterr
  external :: verreg, uinep, verdes
  double precision :: ui(34)
  character(len=80) :: text
  integer :: ierr
  character(len=256) :: padded

  nfail = 0
  nlegacy = 0
  call verreg(legacy_logmes, legacy_bombed, legacy_faterr, ierr)
  if (ierr /= 0) nfail = nfail + 1
  padded = path                                  ! blank-padded, as Fortran does
  ui = -1.0d0
  call uinep(padded, 'sand', ui, ierr)           ! lower case, hidden lengths 256 and 4
  if (ierr /= 0 .or. ui(1) /= 0.4d0 .or. ui(4) /= 2.65d0) then
    write (*, *) 'FAIL legacy UINEP', ierr, ui(1), ui(4)
    nfail = nfail + 1
  end if
  call uinep(padded, 'GRAVEL', ui, ierr)         ! unknown: FATERR through the legacy routine
  if (ierr /= 3 .or. nlegacy /= 1) then
    write (*, *) 'FAIL legacy unknown material', ierr, nlegacy
    nfail = nfail + 1
  end if
  call verdes(4, text, ierr)
  if (ierr /= 0 .or. text(1:4) /= 'deck') then
    write (*, *) 'FAIL legacy VERDES: ', text
    nfail = nfail + 1
  end if
end subroutine legacy_checks
