/* SPDX-License-Identifier: MIT */
/* pdem's C interface: the kernel (pdem/system.hpp) behind opaque handles,
 * for C, Fortran (fortran/pdem.f90) and any language with a C
 * foreign-function interface. Link with -lpdem (pkg-config pdem).
 *
 * Every function that can fail returns a status, PDEM_OK (0) on success,
 * and pdem_last_error() then gives the reason in words (per thread). A
 * refused argument changes nothing; a step whose guard fires
 * (PDEM_ERROR_UNSTABLE) leaves the system unable to step again. No function
 * aborts or exits the host program.
 *
 * Arrays are in grain id order (ids 0, 1, 2, ... in the order of addition).
 * A vector quantity is count x 3, row-major: grain k's x, y, z at 3k, 3k + 1,
 * 3k + 2. Every array call takes the count the caller's array holds, which
 * must equal the number of grains. SI units throughout (docs/library.md).
 *
 * A handle may be used by one thread at a time; different handles are
 * independent. */
#ifndef PDEM_H
#define PDEM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(PDEM_BUILDING_LIBRARY) && defined(__GNUC__)
#define PDEM_API __attribute__((visibility("default")))
#else
#define PDEM_API
#endif

/* The interface's version; pdem_version() gives the library's. */
#define PDEM_C_API_VERSION 1

enum pdem_status {
  PDEM_OK = 0,
  PDEM_ERROR_INVALID_ARGUMENT = 1, /* a value outside its range, refused before use */
  PDEM_ERROR_UNSTABLE = 2,         /* a guard fired in a step: the system cannot be stepped again */
  PDEM_ERROR_OUT_OF_MEMORY = 3,
  PDEM_ERROR_INTERNAL = 4 /* a bug in pdem: please report it with pdem_last_error()'s text */
};

typedef struct pdem_config pdem_config;
typedef struct pdem_system pdem_system;

/* The energy ledger (docs/physics.md), J: stored energies now, transfers
 * since the baseline (the first step or pdem_reset_ledger). */
typedef struct pdem_ledger {
  double kinetic_translational, kinetic_rotational, gravitational, contact_elastic;
  double collision_grain, collision_wall, friction_grain, friction_wall, wall_work;
  double baseline_stored;
  double residual; /* (stored - baseline_stored) - (wall_work - dissipated): the integrator's error */
} pdem_ledger;

/* "0.1.0", and the text of the latest failure in this thread ("" if none). */
PDEM_API const char* pdem_version(void);
PDEM_API const char* pdem_last_error(void);

/* A configuration: the paper's steel grains and contact law, gravity 9.81
 * m/s^2 along -z, and the damper's box as six walls (see pdem_config_clear_walls). */
PDEM_API int pdem_config_create(pdem_config** config);
PDEM_API void pdem_config_destroy(pdem_config* config); /* NULL is allowed */
/* Named settings, as docs/library.md lists them: "contact.kn",
 * "contact.gamma_n", "contact.gamma_t", "contact.mu", "contact.clamp" (0 or 1),
 * "contact.torque_arm" (0 radius, 1 contact point), "contact.onset_correction"
 * (0 or 1), "gravity", "skin_fraction", "max_overlap_fraction",
 * "max_impact_speed", "ledger" (0 or 1), "specialize" (0 or 1), "threads"
 * (0 to 256; 0: one per processor; fewer where the system cannot start them),
 * "instruction_set" (0 automatic, 1 scalar, 2 AVX2, 3 AVX-512). A value
 * is checked when the system is created. */
PDEM_API int pdem_config_set(pdem_config* config, const char* key, double value);
PDEM_API int pdem_config_get(const pdem_config* config, const char* key, double* value);
/* Walls: planes with an inward normal, a point at time 0, and their own
 * velocity (NULL: at rest); at most 16. name may be NULL. */
PDEM_API int pdem_config_clear_walls(pdem_config* config);
PDEM_API int pdem_config_add_wall(pdem_config* config, const double normal[3], const double point[3],
                                  const double velocity[3], const char* name);
/* Periodic along axis 0, 1 or 2 (x, y, z) over [low, low + length); length 0: not periodic. */
PDEM_API int pdem_config_set_periodic(pdem_config* config, int axis, double low, double length);

PDEM_API int pdem_system_create(const pdem_config* config, pdem_system** system);
PDEM_API void pdem_system_destroy(pdem_system* system); /* NULL is allowed */

/* Adds count grains, all or none. velocities, angular_velocities and
 * inertias may be NULL (at rest; solid spheres). first_id (may be NULL)
 * receives the first new grain's id. */
PDEM_API int pdem_add_particles(pdem_system* system, int64_t count, const double* positions, const double* velocities,
                                const double* angular_velocities, const double* radii, const double* masses,
                                const double* inertias, int32_t* first_id);
PDEM_API int pdem_particle_count(const pdem_system* system, int64_t* count);

/* Whole-array state (count x 3 or count). A setter checks every grain
 * before it writes any. Setting positions keeps the neighbour list while
 * the grains stay within half the skin of its build. */
PDEM_API int pdem_get_positions(const pdem_system* system, int64_t count, double* xyz);
PDEM_API int pdem_get_velocities(const pdem_system* system, int64_t count, double* xyz);
PDEM_API int pdem_get_angular_velocities(const pdem_system* system, int64_t count, double* xyz);
PDEM_API int pdem_get_radii(const pdem_system* system, int64_t count, double* radii);
PDEM_API int pdem_get_masses(const pdem_system* system, int64_t count, double* masses);
PDEM_API int pdem_get_inertias(const pdem_system* system, int64_t count, double* inertias);
PDEM_API int pdem_set_positions(pdem_system* system, int64_t count, const double* xyz);
PDEM_API int pdem_set_velocities(pdem_system* system, int64_t count, const double* xyz);
PDEM_API int pdem_set_angular_velocities(pdem_system* system, int64_t count, const double* xyz);
PDEM_API int pdem_set_radii(pdem_system* system, int64_t count, const double* radii);
/* inertias may be NULL: solid spheres at the current radii. */
PDEM_API int pdem_set_masses(pdem_system* system, int64_t count, const double* masses, const double* inertias);

/* The contact forces and torques of the latest evaluation: after a step,
 * the step's (velocity Verlet evaluates them at the predicted velocities);
 * after the state was set, at that state, evaluated now (a host that
 * integrates the grains itself sets them, then asks for these). */
PDEM_API int pdem_evaluate_forces(pdem_system* system);
PDEM_API int pdem_get_forces(pdem_system* system, int64_t count, double* xyz);
PDEM_API int pdem_get_torques(pdem_system* system, int64_t count, double* xyz);
/* Each grain's share of the dissipation rates, W, count x 4: collisional
 * grain-grain, frictional grain-grain, collisional grain-wall, frictional
 * grain-wall (half of each grain-grain contact's rate to each grain). */
PDEM_API int pdem_get_dissipation_rates(pdem_system* system, int64_t count, double* rates);

/* The contacts at the latest force evaluation, each pair once. *count
 * receives their number (also when the capacity is refused); the arrays (each may be NULL; normal and
 * tangential_force 3 per contact) are filled when capacity >= *count, and
 * a smaller non-zero capacity is refused. other is -1 for a wall, whose
 * index is then in wall (else -1). */
PDEM_API int pdem_get_contacts(pdem_system* system, int64_t capacity, int64_t* count, int32_t* particle,
                               int32_t* other, int32_t* wall, double* overlap, double* normal, double* normal_force,
                               double* tangential_force, double* collision_power, double* friction_power);

/* The walls' frame (docs/library.md): every wall is translated by
 * displacement and moves with velocity besides its own. */
PDEM_API int pdem_set_wall_frame(pdem_system* system, const double displacement[3], const double velocity[3]);
/* One velocity-Verlet step of dt, at whose end the frame is at
 * displacement_end moving at velocity_end; pdem_run takes `steps` steps
 * with the frame moving on at its velocity. */
PDEM_API int pdem_step(pdem_system* system, double dt, const double displacement_end[3], const double velocity_end[3]);
PDEM_API int pdem_run(pdem_system* system, double dt, int64_t steps);
/* The largest time step a step accepts (the elastic contact time of the
 * lightest pair at max_impact_speed), s. */
PDEM_API int pdem_max_time_step(const pdem_system* system, double* dt);
PDEM_API int pdem_time(const pdem_system* system, double* time);
PDEM_API int pdem_steps(const pdem_system* system, int64_t* steps);

PDEM_API int pdem_get_ledger(pdem_system* system, pdem_ledger* ledger);
PDEM_API int pdem_reset_ledger(pdem_system* system);
/* What the grains exert on each wall, in the order added: force (3 per
 * wall), power (force . wall velocity, W) and the onset impulse of the
 * latest step (3 per wall, N s); each array may be NULL. count: the walls
 * the arrays hold, which must equal the system's (pdem_wall_count). */
PDEM_API int pdem_wall_count(const pdem_system* system, int* count);
PDEM_API int pdem_get_wall_loads(pdem_system* system, int count, double* force, double* power,
                                 double* onset_impulse);

#ifdef __cplusplus
}
#endif

#endif /* PDEM_H */
