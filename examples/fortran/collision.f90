! SPDX-License-Identifier: MIT
! An outside Fortran program against the installed libpdem, through the
! installed module source (share/pdem/fortran/pdem.f90): two elastic grains
! collide head-on and must come apart at their approach speed, with the
! ledger closed; a wrong count must be refused. The grains are added without
! the optional first_id, and the version is read as a Fortran string. Stops with code 1 on failure.
program collision
  use, intrinsic :: iso_c_binding
  use pdem
  implicit none
  type(c_ptr) :: config, system
  real(c_double) :: positions(3, 2), radii(2), masses(2), v(3, 2), rebound
  real(c_double), target :: velocities(3, 2)
  type(pdem_ledger) :: ledger
  real(c_double) :: mu

  positions = reshape([0.05d0, 0.05d0, 0.0531d0, 0.05d0, 0.05d0, 0.0469d0], [3, 2])
  velocities = reshape([0d0, 0d0, -0.5d0, 0d0, 0d0, 0.5d0], [3, 2])
  radii = 0.003d0
  masses = 9.08d-4
  print '(2a)', 'Fortran: pdem ', pdem_version_f()
  if (len(pdem_version_f()) < 5) stop 1
  call check(pdem_config_create(config))
  call check(pdem_config_clear_walls(config))
  call check(pdem_config_add_wall_f(config, [0d0, 0d0, 1d0], [0d0, 0d0, 0d0], name="floor"))
  call check(pdem_config_get_f(config, "contact.mu", mu))
  if (mu /= 0.3d0) stop 1
  call check(pdem_config_set_f(config, "gravity", 0d0))
  call check(pdem_config_set_f(config, "contact.gamma_n", 0d0))
  call check(pdem_config_set_f(config, "contact.gamma_t", 0d0))
  call check(pdem_system_create(config, system))
  call pdem_config_destroy(config)
  call check(pdem_add_particles(system, 2_c_int64_t, positions, c_loc(velocities), c_null_ptr, radii, masses, &
                                c_null_ptr))  ! first_id left out
  call check(pdem_run(system, 1d-7, 10000_c_int64_t))
  call check(pdem_get_velocities(system, 2_c_int64_t, v))
  call check(pdem_get_ledger(system, ledger))
  rebound = v(3, 1) - v(3, 2)
  print '(a, f12.9, a, es10.3, a)', 'Fortran: rebound ', rebound, ' m/s, ledger residual ', ledger%residual, ' J'
  if (abs(rebound - 1d0) > 1d-6 .or. abs(ledger%residual) > 1d-9) stop 1
  if (pdem_get_velocities(system, 3_c_int64_t, v) /= PDEM_ERROR_INVALID_ARGUMENT) stop 1
  print '(2a)', 'Fortran: refused a wrong count: ', pdem_last_error_f()
  call pdem_system_destroy(system)

contains

  subroutine check(status)
    integer(c_int), intent(in) :: status
    if (status /= PDEM_OK) then
      print '(2a)', 'failed: ', pdem_last_error_f()
      stop 1
    end if
  end subroutine

end program collision
