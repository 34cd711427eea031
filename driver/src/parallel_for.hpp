// SPDX-License-Identifier: MIT
#pragma once
// Independent work items run in parallel (OpenMP), with the first failure
// rethrown on the calling thread once all have ended: an exception must not
// leave an OpenMP region.

#include <cstddef>
#include <exception>

namespace pdem::damper {

// The team for independent work items: `requested` threads, or with 0
// OpenMP's default (OMP_NUM_THREADS or the processors), never more than the
// processors, nor more than the system can start (pdem/threads.hpp):
// OMP_NUM_THREADS=100000 or a memory limit would otherwise start threads
// until their creation failed, and libgomp then ends the process. The items
// are independent, so the results do not depend on the team.
int worker_threads(int requested);

template <class Body>
void parallel_for(std::size_t count, const Body& body) {
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic) num_threads(worker_threads(0))
  for (std::size_t k = 0; k < count; ++k) {
    try {
      body(k);
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace pdem::damper
