/* An outside C program against the installed libpdem, built with
 * pkg-config: two damped grains collide head-on inside a box without
 * gravity. Their rebound speed must match the restitution that pdem's
 * own ledger implies, the ledger must close, the dissipation rates must
 * integrate to its collisional account, and a bad call must be refused
 * with a status and a text. Exit code 0 on success. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <pdem/pdem.h>

#define CHECK(call)                                                         \
  do {                                                                      \
    if ((call) != PDEM_OK) {                                                \
      fprintf(stderr, "%s failed: %s\n", #call, pdem_last_error());         \
      return 1;                                                             \
    }                                                                       \
  } while (0)

int main(void) {
  pdem_config* config;
  pdem_system* system;
  const double positions[6] = {0.05, 0.05, 0.0531, 0.05, 0.05, 0.0469};
  const double velocities[6] = {0.0, 0.0, -0.5, 0.0, 0.0, 0.5};
  const double radii[2] = {0.003, 0.003}, masses[2] = {9.08e-4, 9.08e-4};
  const double dt = 1e-7;
  double v[6], rates[8], before = 0.0, integral = 0.0, kinetic_in, kinetic_out, rebound;
  pdem_ledger ledger;
  int32_t first;
  int k, status;

  CHECK(pdem_config_create(&config));
  CHECK(pdem_config_clear_walls(config));
  CHECK(pdem_config_set(config, "gravity", 0.0));
  CHECK(pdem_config_set(config, "contact.gamma_t", 0.0));
  CHECK(pdem_system_create(config, &system));
  pdem_config_destroy(config);
  CHECK(pdem_add_particles(system, 2, positions, velocities, NULL, radii, masses, NULL, &first));
  CHECK(pdem_reset_ledger(system));
  for (k = 0; k < 10000; ++k) {
    CHECK(pdem_run(system, dt, 1));
    CHECK(pdem_get_dissipation_rates(system, 2, rates));
    integral += 0.5 * dt * (before + rates[0] + rates[4]);
    before = rates[0] + rates[4];
  }
  CHECK(pdem_get_velocities(system, 2, v));
  CHECK(pdem_get_ledger(system, &ledger));
  kinetic_in = 2 * 0.5 * masses[0] * 0.25;
  kinetic_out = ledger.kinetic_translational;
  rebound = v[2] - v[5];
  printf("C: rebound %.6f m/s (restitution %.6f), energy lost %.6g J, collisional account %.6g J, "
         "integral of the rates %.6g J, residual %.3g J\n",
         rebound, rebound / 1.0, kinetic_in - kinetic_out, ledger.collision_grain, integral, ledger.residual);
  /* The rebound's energy is what the ledger says the collision kept. */
  if (!(rebound > 0.5 && rebound < 1.0)) return 1;
  if (fabs(0.25 * masses[0] * rebound * rebound - kinetic_out) > 1e-9 * kinetic_in) return 1;
  if (fabs((kinetic_in - kinetic_out) - ledger.collision_grain) > 1e-4 * ledger.collision_grain) return 1;
  if (fabs(integral - ledger.collision_grain) > 1e-3 * ledger.collision_grain) return 1;

  status = pdem_get_velocities(system, 3, v);
  if (status != PDEM_ERROR_INVALID_ARGUMENT || strstr(pdem_last_error(), "got 3") == NULL) return 1;
  pdem_system_destroy(system);
  printf("C: refused a wrong count: %s\n", pdem_last_error());
  return 0;
}
