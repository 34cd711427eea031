// Two grains collide head-on at 1 m/s without damping: they must come apart
// at 1 m/s (restitution 1 to 1e-6) and the ledger must close; a bad mass must
// be refused with a pdem::Error. Exit code 0 on success.
#include <pdem/error.hpp>
#include <pdem/system.hpp>

#include <cmath>
#include <cstdio>

int main() {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.1, 0.1, 0.1});
  config.gravity = 0.0;
  config.contact.gamma_n = config.contact.gamma_t = 0.0;
  pdem::System system(config);
  pdem::ParticleState a, b;
  a.position = {0.05, 0.05, 0.053};
  a.velocity = {0.0, 0.0, -0.5};
  b.position = {0.05, 0.05, 0.047};
  b.velocity = {0.0, 0.0, 0.5};
  system.add_particle(a);
  system.add_particle(b);
  for (int k = 0; k < 2000; ++k) system.step(1e-7);
  const double separation_speed = system.particle(0).velocity.z - system.particle(1).velocity.z;
  const double residual = std::fabs(system.ledger().residual());
  bool refused = false;
  try {
    pdem::ParticleState bad = a;
    bad.mass = -1.0;
    system.add_particle(bad);
  } catch (const pdem::Error&) {
    refused = true;
  }
  std::printf("separation speed %.9f m/s, ledger residual %.3g J, bad mass refused: %s\n", separation_speed, residual,
              refused ? "yes" : "no");
  return std::fabs(separation_speed - 1.0) < 1e-6 && residual < 1e-9 && refused ? 0 : 1;
}
