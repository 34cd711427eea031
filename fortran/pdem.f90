! SPDX-License-Identifier: MIT
! pdem's C interface (pdem.h) for Fortran, through iso_c_binding. Compile
! this file with your own compiler (installed under share/pdem/fortran) and
! link with -lpdem (pkg-config pdem). Handles are type(c_ptr); statuses are
! integer(c_int), PDEM_OK = 0. Arrays are in grain id order; a vector
! quantity is a real(c_double) array of shape (3, count): Fortran's column
! order then puts grain k's x, y, z side by side, as pdem.h's count x 3
! row-major arrays do. Optional arrays of pdem.h (those that may be NULL)
! are type(c_ptr), value: pass c_null_ptr, or c_loc of a target array;
! pdem_add_particles' first_id is an optional argument (leave it out).
! pdem_config_set_f, pdem_config_get_f, pdem_config_add_wall_f,
! pdem_last_error_f and pdem_version_f take and give Fortran strings (pass
! those, not a Fortran string to the C names, which need a terminating
! c_null_char).
! Fortran 2018 (an OPTIONAL argument of a BIND(C) interface, first_id);
! gfortran 9 and later, -std=f2018.
module pdem
  use, intrinsic :: iso_c_binding
  implicit none
  private :: c_string, fortran_string

  integer(c_int), parameter :: PDEM_OK = 0, PDEM_ERROR_INVALID_ARGUMENT = 1, PDEM_ERROR_UNSTABLE = 2, &
                               PDEM_ERROR_OUT_OF_MEMORY = 3, PDEM_ERROR_INTERNAL = 4

  type, bind(c) :: pdem_ledger
    real(c_double) :: kinetic_translational, kinetic_rotational, gravitational, contact_elastic
    real(c_double) :: collision_grain, collision_wall, friction_grain, friction_wall, wall_work
    real(c_double) :: baseline_stored, residual
  end type pdem_ledger

  interface
    function pdem_version() bind(c, name="pdem_version")
      import :: c_ptr
      type(c_ptr) :: pdem_version
    end function
    function pdem_last_error() bind(c, name="pdem_last_error")
      import :: c_ptr
      type(c_ptr) :: pdem_last_error
    end function

    integer(c_int) function pdem_config_create(config) bind(c, name="pdem_config_create")
      import :: c_int, c_ptr
      type(c_ptr), intent(out) :: config
    end function
    subroutine pdem_config_destroy(config) bind(c, name="pdem_config_destroy")
      import :: c_ptr
      type(c_ptr), value :: config
    end subroutine
    integer(c_int) function pdem_config_set(config, key, value) bind(c, name="pdem_config_set")
      import :: c_int, c_ptr, c_char, c_double
      type(c_ptr), value :: config
      character(kind=c_char), intent(in) :: key(*)
      real(c_double), value :: value
    end function
    integer(c_int) function pdem_config_get(config, key, value) bind(c, name="pdem_config_get")
      import :: c_int, c_ptr, c_char, c_double
      type(c_ptr), value :: config
      character(kind=c_char), intent(in) :: key(*)
      real(c_double), intent(out) :: value
    end function
    integer(c_int) function pdem_config_clear_walls(config) bind(c, name="pdem_config_clear_walls")
      import :: c_int, c_ptr
      type(c_ptr), value :: config
    end function
    integer(c_int) function pdem_config_add_wall(config, normal, point, velocity, name) &
        bind(c, name="pdem_config_add_wall")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: config
      real(c_double), intent(in) :: normal(3), point(3)
      type(c_ptr), value :: velocity, name
    end function
    integer(c_int) function pdem_config_set_periodic(config, axis, low, length) bind(c, name="pdem_config_set_periodic")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: config
      integer(c_int), value :: axis
      real(c_double), value :: low, length
    end function

    integer(c_int) function pdem_system_create(config, system) bind(c, name="pdem_system_create")
      import :: c_int, c_ptr
      type(c_ptr), value :: config
      type(c_ptr), intent(out) :: system
    end function
    subroutine pdem_system_destroy(system) bind(c, name="pdem_system_destroy")
      import :: c_ptr
      type(c_ptr), value :: system
    end subroutine
    integer(c_int) function pdem_add_particles(system, count, positions, velocities, angular_velocities, radii, &
                                               masses, inertias, first_id) bind(c, name="pdem_add_particles")
      import :: c_int, c_ptr, c_int64_t, c_double, c_int32_t
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: positions(3, *)
      type(c_ptr), value :: velocities, angular_velocities
      real(c_double), intent(in) :: radii(*), masses(*)
      type(c_ptr), value :: inertias
      integer(c_int32_t), intent(out), optional :: first_id  ! absent: NULL, as pdem.h allows
    end function
    integer(c_int) function pdem_particle_count(system, count) bind(c, name="pdem_particle_count")
      import :: c_int, c_ptr, c_int64_t
      type(c_ptr), value :: system
      integer(c_int64_t), intent(out) :: count
    end function

    integer(c_int) function pdem_get_positions(system, count, xyz) bind(c, name="pdem_get_positions")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: xyz(3, *)
    end function
    integer(c_int) function pdem_get_velocities(system, count, xyz) bind(c, name="pdem_get_velocities")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: xyz(3, *)
    end function
    integer(c_int) function pdem_get_angular_velocities(system, count, xyz) bind(c, name="pdem_get_angular_velocities")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: xyz(3, *)
    end function
    integer(c_int) function pdem_get_radii(system, count, radii) bind(c, name="pdem_get_radii")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: radii(*)
    end function
    integer(c_int) function pdem_get_masses(system, count, masses) bind(c, name="pdem_get_masses")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: masses(*)
    end function
    integer(c_int) function pdem_get_inertias(system, count, inertias) bind(c, name="pdem_get_inertias")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: inertias(*)
    end function
    integer(c_int) function pdem_set_positions(system, count, xyz) bind(c, name="pdem_set_positions")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: xyz(3, *)
    end function
    integer(c_int) function pdem_set_velocities(system, count, xyz) bind(c, name="pdem_set_velocities")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: xyz(3, *)
    end function
    integer(c_int) function pdem_set_angular_velocities(system, count, xyz) bind(c, name="pdem_set_angular_velocities")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: xyz(3, *)
    end function
    integer(c_int) function pdem_set_radii(system, count, radii) bind(c, name="pdem_set_radii")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: radii(*)
    end function
    integer(c_int) function pdem_set_masses(system, count, masses, inertias) bind(c, name="pdem_set_masses")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: masses(*)
      type(c_ptr), value :: inertias
    end function

    integer(c_int) function pdem_evaluate_forces(system) bind(c, name="pdem_evaluate_forces")
      import :: c_int, c_ptr
      type(c_ptr), value :: system
    end function
    integer(c_int) function pdem_get_forces(system, count, xyz) bind(c, name="pdem_get_forces")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: xyz(3, *)
    end function
    integer(c_int) function pdem_get_torques(system, count, xyz) bind(c, name="pdem_get_torques")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: xyz(3, *)
    end function
    integer(c_int) function pdem_get_dissipation_rates(system, count, rates) bind(c, name="pdem_get_dissipation_rates")
      import :: c_int, c_ptr, c_int64_t, c_double
      type(c_ptr), value :: system
      integer(c_int64_t), value :: count
      real(c_double), intent(out) :: rates(4, *)
    end function
    integer(c_int) function pdem_get_contacts(system, capacity, count, particle, other, wall, overlap, normal, &
                                              normal_force, tangential_force, collision_power, friction_power) &
        bind(c, name="pdem_get_contacts")
      import :: c_int, c_ptr, c_int64_t
      type(c_ptr), value :: system
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: count
      type(c_ptr), value :: particle, other, wall, overlap, normal, normal_force, tangential_force, &
                            collision_power, friction_power
    end function

    integer(c_int) function pdem_set_wall_frame(system, displacement, velocity) bind(c, name="pdem_set_wall_frame")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: system
      real(c_double), intent(in) :: displacement(3), velocity(3)
    end function
    integer(c_int) function pdem_step(system, dt, displacement_end, velocity_end) bind(c, name="pdem_step")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: system
      real(c_double), value :: dt
      real(c_double), intent(in) :: displacement_end(3), velocity_end(3)
    end function
    integer(c_int) function pdem_run(system, dt, steps) bind(c, name="pdem_run")
      import :: c_int, c_ptr, c_double, c_int64_t
      type(c_ptr), value :: system
      real(c_double), value :: dt
      integer(c_int64_t), value :: steps
    end function
    integer(c_int) function pdem_max_time_step(system, dt) bind(c, name="pdem_max_time_step")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: system
      real(c_double), intent(out) :: dt
    end function
    integer(c_int) function pdem_time(system, time) bind(c, name="pdem_time")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: system
      real(c_double), intent(out) :: time
    end function
    integer(c_int) function pdem_steps(system, steps) bind(c, name="pdem_steps")
      import :: c_int, c_ptr, c_int64_t
      type(c_ptr), value :: system
      integer(c_int64_t), intent(out) :: steps
    end function

    integer(c_int) function pdem_get_ledger(system, ledger) bind(c, name="pdem_get_ledger")
      import :: c_int, c_ptr, pdem_ledger
      type(c_ptr), value :: system
      type(pdem_ledger), intent(out) :: ledger
    end function
    integer(c_int) function pdem_reset_ledger(system) bind(c, name="pdem_reset_ledger")
      import :: c_int, c_ptr
      type(c_ptr), value :: system
    end function
    integer(c_int) function pdem_wall_count(system, count) bind(c, name="pdem_wall_count")
      import :: c_int, c_ptr
      type(c_ptr), value :: system
      integer(c_int), intent(out) :: count
    end function
    integer(c_int) function pdem_get_wall_loads(system, count, force, power, onset_impulse) &
        bind(c, name="pdem_get_wall_loads")
      import :: c_int, c_ptr
      type(c_ptr), value :: system
      integer(c_int), value :: count
      type(c_ptr), value :: force, power, onset_impulse
    end function
  end interface

contains

  ! key, null-terminated for C.
  function c_string(text) result(c)
    character(len=*), intent(in) :: text
    character(kind=c_char, len=len_trim(text) + 1) :: c
    c = trim(text) // c_null_char
  end function

  integer(c_int) function pdem_config_set_f(config, key, value)
    type(c_ptr), intent(in) :: config
    character(len=*), intent(in) :: key
    real(c_double), intent(in) :: value
    pdem_config_set_f = pdem_config_set(config, c_string(key), value)
  end function

  integer(c_int) function pdem_config_get_f(config, key, value)
    type(c_ptr), intent(in) :: config
    character(len=*), intent(in) :: key
    real(c_double), intent(out) :: value
    pdem_config_get_f = pdem_config_get(config, c_string(key), value)
  end function

  ! A wall with an optional velocity (default: at rest) and name.
  integer(c_int) function pdem_config_add_wall_f(config, normal, point, velocity, name)
    type(c_ptr), intent(in) :: config
    real(c_double), intent(in) :: normal(3), point(3)
    real(c_double), intent(in), optional, target :: velocity(3)
    character(len=*), intent(in), optional :: name
    character(kind=c_char, len=:), allocatable, target :: c_name
    type(c_ptr) :: velocity_ptr, name_ptr
    velocity_ptr = c_null_ptr
    name_ptr = c_null_ptr
    if (present(velocity)) velocity_ptr = c_loc(velocity)
    if (present(name)) then
      c_name = c_string(name)
      name_ptr = c_loc(c_name)
    end if
    pdem_config_add_wall_f = pdem_config_add_wall(config, normal, point, velocity_ptr, name_ptr)
  end function

  ! The latest failure's text in this thread, as a Fortran string.
  function pdem_last_error_f() result(text)
    character(len=:), allocatable :: text
    text = fortran_string(pdem_last_error())
  end function

  ! pdem_version() as a Fortran string ("0.1.0").
  function pdem_version_f() result(text)
    character(len=:), allocatable :: text
    text = fortran_string(pdem_version())
  end function

  ! A NUL-terminated C string as a Fortran string.
  function fortran_string(c_text) result(text)
    type(c_ptr), intent(in) :: c_text
    character(len=:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    interface
      function strlen(s) bind(c, name="strlen")
        import :: c_ptr, c_size_t
        type(c_ptr), value :: s
        integer(c_size_t) :: strlen
      end function
    end interface
    integer :: k, n
    n = int(strlen(c_text))
    call c_f_pointer(c_text, chars, [n])
    allocate(character(len=n) :: text)
    do k = 1, n
      text(k:k) = chars(k)
    end do
  end function

end module pdem
