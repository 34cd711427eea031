// SPDX-License-Identifier: MIT
// A failed allocation anywhere in a kernel call reaches the host as
// pdem::Error of kind out_of_memory, never as std::bad_alloc or a crash:
// this program replaces the global operator new with one that fails its
// n-th call, for every n a call makes, and makes each call of the public
// API that allocates (the neighbour list's build in a query or a step, the
// contact list) run into it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "pdem/error.hpp"
#include "pdem/system.hpp"

#include "replaced_allocator.hpp"

using pdem::testing::allocations_left;

namespace {

// A settled-looking bed of 64 grains on a lattice, touching the floor.
pdem::System bed() {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.05, 0.05, 0.1});
  pdem::System s(config);
  for (int k = 0; k < 64; ++k) {
    pdem::ParticleState p;
    p.radius = 0.003;
    p.mass = 9.08e-4;
    p.position = {0.004 + 0.00602 * (k % 8), 0.004 + 0.00602 * ((k / 8) % 8), 0.00299};
    s.add_particle(p);
  }
  return s;
}

enum class Call { ledger, contacts, contact_force, step };

// Runs the call with the n-th allocation failing; true if no allocation was left to fail.
bool run_failing_at(Call call, long n) {
  pdem::System s = bed();
  allocations_left = n;
  bool reached_the_end = false;
  try {
    switch (call) {
      case Call::ledger: s.ledger(); break;
      case Call::contacts: s.contacts(); break;
      case Call::contact_force: s.contact_force(5); break;
      case Call::step: s.step(1e-6); break;
    }
    reached_the_end = allocations_left.load() != -1 || n < 0;  // the call made fewer than n + 1 allocations
  } catch (const pdem::Error& e) {
    allocations_left = -1;
    EXPECT_EQ(e.kind(), pdem::ErrorKind::out_of_memory) << static_cast<int>(call) << " at allocation " << n;
    // Afterwards the System answers (unchanged) or refuses with an Error (its list build failed), never crashes.
    try {
      s.ledger();
    } catch (const pdem::Error& later) {
      EXPECT_EQ(later.kind(), pdem::ErrorKind::out_of_memory) << "the refusal names the failure's kind";
    } catch (...) {
      ADD_FAILURE() << "a foreign exception after the failure of call " << static_cast<int>(call);
    }
  } catch (...) {
    allocations_left = -1;
    ADD_FAILURE() << "a foreign exception from call " << static_cast<int>(call) << " at allocation " << n;
  }
  allocations_left = -1;
  return reached_the_end;
}

TEST(AllocationFailure, EveryAllocatingCallReportsOutOfMemoryAsAPdemError) {
  // One run of every call first, with nothing failing: what is allocated once
  // per process (the OpenMP runtime's threads, whose own allocations are not
  // pdem's to translate) is then in place.
  for (const Call call : {Call::ledger, Call::contacts, Call::contact_force, Call::step}) run_failing_at(call, -1);
  for (const Call call : {Call::ledger, Call::contacts, Call::contact_force, Call::step}) {
    long n = 0;
    while (n < 10000 && !run_failing_at(call, n)) ++n;
    EXPECT_GT(n, 0) << "call " << static_cast<int>(call) << " allocated nothing: the test tests nothing";
    EXPECT_LT(n, 10000) << "call " << static_cast<int>(call) << " never completed";
  }
}

}  // namespace
