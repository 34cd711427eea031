// SPDX-License-Identifier: MIT
// OpenMP over grains: two and three threads give the trajectory of one, bit
// for bit (each grain's force is computed by one thread, from the same data),
// and the ledger's sums differ only by the order of additions. In the box all
// drift each group just ahead of its forces (9000 grains: above
// drift_ahead_from_grains); several threads first drift the ends of their
// ranges that the other threads read, so a grain read before its drift would
// show here. Across periods the list also pairs grains at the two ends of a
// row of cells (a pair across y links cells n_x (n_y - 1) apart), which
// lengthens the lookahead that each thread drifts ahead by.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>

#include "random_grains.hpp"

// Whether this build has AddressSanitizer (GCC's macro, clang's feature test).
#if defined(__SANITIZE_ADDRESS__)
#define PDEM_TEST_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PDEM_TEST_ADDRESS_SANITIZER 1
#endif
#endif

namespace {

struct Result {
  std::vector<pdem::ParticleState> grains;
  pdem::EnergyLedger ledger;
  pdem::ContactLawCounts law;
};

// periodic: the box's side walls replaced by periods along x and y, so that
// the list holds pairs across them.
Result shaken_bed(int threads, bool periodic = false) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.1, 0.1, 0.12});
  pdem::System layout(config);  // the grains, placed in the box
  pdem::testing::add_random_grains(layout, 9000, 0.0025, 6e-4, 1.0, 0.3, 30.0, 4, 0.0, 0.1);
  if (periodic) {
    config.walls.erase(config.walls.begin(), config.walls.begin() + 4);  // floor and ceiling stay
    config.periodic[0] = {0.0, 0.1}, config.periodic[1] = {0.0, 0.1};
  }
  config.threads = threads;
  pdem::System system(config);
  for (const pdem::ParticleState& grain : pdem::testing::grain_states(layout)) system.add_particle(grain);
  pdem::testing::shake(system, 300, 2e-7, 0.001, 50);
  return Result{pdem::testing::grain_states(system), system.ledger(), system.contact_law_counts()};
}

void expect_threads_reproduce_one_thread(bool periodic) {
  if (pdem::detect_instruction_set() == pdem::InstructionSet::scalar)
    GTEST_SKIP() << "the scalar kernel is serial: nothing to compare";
  const Result one = shaken_bed(1, periodic), two = shaken_bed(2, periodic), again = shaken_bed(2, periodic);
  // Three threads: a middle range, both of whose ends border another range.
  const Result three = shaken_bed(3, periodic);
  ASSERT_EQ(one.grains.size(), 9000u);
  for (const Result* other : {&two, &three}) {
    std::size_t differing = 0;
    for (std::size_t i = 0; i < one.grains.size(); ++i) {
      const auto& a = one.grains[i];
      const auto& b = other->grains[i];
      differing += a.position.x != b.position.x || a.position.y != b.position.y || a.position.z != b.position.z ||
                   a.velocity.x != b.velocity.x || a.angular_velocity.y != b.angular_velocity.y;
    }
    EXPECT_EQ(differing, 0u) << (other == &two ? "two" : "three") << " threads";
  }
  // Each thread counts the law's evaluations over its own groups: the same totals.
  EXPECT_GT(one.law.contacts, 0);
  EXPECT_EQ(one.law.evaluations, two.law.evaluations);
  EXPECT_EQ(one.law.contacts, two.law.contacts);
  EXPECT_GT(one.ledger.collision_grain, 0.0);
  EXPECT_NEAR(one.ledger.collision_grain, two.ledger.collision_grain, 1e-12 * one.ledger.collision_grain);
  EXPECT_NEAR(one.ledger.friction_grain, two.ledger.friction_grain, 1e-12 * one.ledger.friction_grain);
  // The same thread count gives the same numbers, run after run.
  EXPECT_EQ(two.ledger.collision_grain, again.ledger.collision_grain);
  EXPECT_EQ(two.ledger.residual(), again.ledger.residual());
}

TEST(Threads, TwoAndThreeThreadsReproduceOneThreadExactly) { expect_threads_reproduce_one_thread(false); }
TEST(Threads, TwoAndThreeThreadsReproduceOneThreadExactlyAcrossPeriods) { expect_threads_reproduce_one_thread(true); }

TEST(Threads, ZeroThreadsIsOnePerProcessor) {
  pdem::SystemConfig config;
  config.threads = 0;
  EXPECT_EQ(pdem::System(config).threads(), std::min(pdem::processors(), pdem::max_kernel_threads));
  config.threads = 3;
  EXPECT_EQ(pdem::System(config).threads(), 3);  // as asked, beyond the processors too
}

// The process's virtual memory now, bytes (VmSize of /proc/self/status).
std::size_t virtual_memory_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  return 0;
}

// The death test's body: exits 0 where the team shrank and the steps ran.
[[noreturn]] void step_256_threads_under_a_memory_limit() {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.1, 0.1, 0.12});
  config.threads = 256;
  pdem::System system(config);
  pdem::testing::add_random_grains(system, 8000, 0.0025, 6e-4, 1.0, 0.3, 30.0, 4, 0.0, 0.1);
  // Room for the grains' steps and some 20 thread stacks of 8 MB, not for 255.
  const rlimit limit{virtual_memory_bytes() + (200u << 20), RLIM_INFINITY};
  if (setrlimit(RLIMIT_AS, &limit) != 0) std::exit(3);
  pdem::testing::shake(system, 20, 2e-7, 0.001, 50);
  std::exit(system.threads() > 1 && system.threads() < 256 ? 0 : 4);
}

// A host that asks for 256 threads under a memory limit that leaves room for
// a few stacks: libgomp, asked for the team, would print "Thread creation
// failed" and end the process; the System runs with the team the system
// allows. Run in a fresh process (a death test, re-executed), whose limit
// and OpenMP threads are its own.
TEST(Threads, ATeamTheSystemCannotStartShrinksInsteadOfEndingTheHost) {
#if PDEM_TEST_ADDRESS_SANITIZER
  GTEST_SKIP() << "AddressSanitizer's shadow memory leaves no room under an address-space limit";
#endif
  if (pdem::detect_instruction_set() == pdem::InstructionSet::scalar) GTEST_SKIP() << "the scalar kernel is serial";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(step_256_threads_under_a_memory_limit(), ::testing::ExitedWithCode(0), "");
}

}  // namespace
