#pragma once
// OpenMP over grains: fixed, contiguous ranges of grains, one per thread, with
// partial results combined in thread order, so that a run's numbers depend on
// the thread count only (never on scheduling).

#include <omp.h>

#include <cstdint>

namespace pdem {

// Grains per thread below which threads cost more than they save.
inline constexpr std::int64_t grains_per_thread_minimum = 2048;
inline constexpr int max_threads = 256;

inline bool use_threads(int threads, std::int64_t grains) {
  return threads > 1 && grains >= 2 * grains_per_thread_minimum;
}

// body(first, last) -> Partial for the grains [first, last); the partials are
// combined in thread order by combine(total, partial).
template <class Partial, class Body, class Combine>
Partial over_grain_ranges(std::int64_t grains, int threads, Body body, Combine combine) {
  if (!use_threads(threads, grains)) return body(0, grains);
  Partial partial[max_threads];
  int team = 1;
#pragma omp parallel num_threads(threads < max_threads ? threads : max_threads)
  {
#pragma omp single
    team = omp_get_num_threads();
    const int thread = omp_get_thread_num();
    partial[thread] = body(grains * thread / team, grains * (thread + 1) / team);
  }
  Partial total = partial[0];
  for (int t = 1; t < team; ++t) total = combine(total, partial[t]);
  return total;
}

}  // namespace pdem
