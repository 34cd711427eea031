// SPDX-License-Identifier: MIT
// The time step allocates nothing: this program replaces the global operator
// new and counts its calls while the paper's damper steps (spring and
// prescribed modes, ledger on). A neighbour-list rebuild may grow the list's
// storage when it holds more pairs than any earlier build did, so steps that
// rebuild are left out. (The structure-of-arrays state uses
// aligned_alloc, which only grows in add_particle and reserve.)
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "damper.hpp"

#include "replaced_allocator.hpp"

using pdem::testing::allocations;

namespace {

void expect_steps_allocate_nothing(const char* mode) {
  pdem::damper::Scene scene;
  scene.drive.mode = mode;
  pdem::damper::Damper damper(scene);
  damper.settle();
  damper.start_drive(15.0);
  for (int k = 0; k < 2000; ++k) damper.step();  // the list's storage reaches its working size
  long in_plain_steps = 0, plain_steps = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::size_t builds = damper.grains().neighbor_list_builds();
    const long before = allocations.load();
    damper.step();
    if (damper.grains().neighbor_list_builds() == builds) in_plain_steps += allocations.load() - before, ++plain_steps;
  }
  EXPECT_GT(plain_steps, 10000) << mode;
  EXPECT_EQ(in_plain_steps, 0) << mode << ": allocations in " << plain_steps << " steps without a list rebuild";
}

TEST(Allocation, DamperStepsWithoutRebuildAllocateNothing) {
  expect_steps_allocate_nothing("spring");
  expect_steps_allocate_nothing("prescribed");
}

}  // namespace
