// SPDX-License-Identifier: MIT
// An outside C++ program against the installed pdem::damper: the installed
// paper scene (PREFIX/share/pdem/scenes, its path the first argument) with
// 30 grains, settled and driven for two cycles at 15 Hz; the damper's ledger
// must close to 1e-3 of the energy that flowed, with the grains dissipating.
// Exit code 0 on success.
#include <cmath>
#include <cstdio>

#include "damper.hpp"
#include "scene.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  pdem::damper::Scene scene = pdem::damper::load_scene(argv[1]);
  scene.grains.count = 30;
  pdem::damper::Damper damper(scene);
  damper.settle();
  damper.start_drive(15.0);
  for (std::int64_t k = 0; k < 2 * damper.steps_per_cycle(); ++k) damper.step();
  const pdem::damper::DamperLedger ledger = damper.ledger();
  const double throughput = std::fabs(ledger.base_work) + ledger.dashpot + ledger.grains.dissipated();
  std::printf("C++ damper: W_base %.4g J, grains dissipated %.4g J, residual %.3g J\n", ledger.base_work,
              ledger.grains.dissipated(), ledger.residual());
  return ledger.grains.dissipated() > 0.0 && std::fabs(ledger.residual()) < 1e-3 * throughput ? 0 : 1;
}
