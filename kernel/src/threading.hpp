// SPDX-License-Identifier: MIT
#pragma once
// OpenMP over grains: fixed, contiguous ranges of neighbour-list groups, one
// per thread, with partial results combined in thread order, so that a run's
// numbers depend on the thread count only (never on scheduling).
//
// Used by the vector passes, which are compiled per instruction set: this
// header therefore holds only templates (their instances carry the caller's
// types) and constants, no out-of-line function another unit could share.

#include <omp.h>

#include <cstdint>

namespace pdem {

// Grains per thread below which threads cost more than they save.
inline constexpr std::int64_t grains_per_thread_minimum = 2048;
inline constexpr int max_threads = 256;

// Whether over_group_ranges splits a system of `grains` grains between
// threads. A template on a type of the caller's, like everything here.
template <class Caller>
constexpr bool uses_threads(std::int64_t grains, int threads) {
  return threads > 1 && grains >= 2 * grains_per_thread_minimum;
}

// over_group_ranges with threads: one range of groups per thread of the team.
template <class Partial, class Body, class Combine>
[[gnu::noinline]] Partial over_thread_ranges(std::int64_t groups, int threads, Body& body, Combine& combine) {
  // Out of line: its partials (up to max_threads of the pass's totals, about
  // 280 kB) are then on the stack only where threads run, not in every
  // pass, some of which run on the small stacks of a sweep's worker threads.
  Partial partial[max_threads];
  int team = 1;
#pragma omp parallel num_threads(threads < max_threads ? threads : max_threads)
  {
#pragma omp single
    team = omp_get_num_threads();
    const int thread = omp_get_thread_num();
    partial[thread] = body(groups * thread / team, groups * (thread + 1) / team);
  }
  Partial total = partial[0];
  for (int t = 1; t < team; ++t) total = combine(total, partial[t]);
  return total;
}

// body(first, last) -> Partial for the groups [first, last) of a system of
// `grains` grains; the partials are combined in thread order by
// combine(total, partial).
template <class Partial, class Body, class Combine>
Partial over_group_ranges(std::int64_t groups, std::int64_t grains, int threads, Body body, Combine combine) {
  if (!uses_threads<Body>(grains, threads)) return body(0, groups);
  return over_thread_ranges<Partial>(groups, threads, body, combine);
}

}  // namespace pdem
