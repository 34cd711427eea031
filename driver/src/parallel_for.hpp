// SPDX-License-Identifier: MIT
#pragma once
// Independent work items run in parallel (OpenMP), with the first failure
// rethrown on the calling thread once all have ended: an exception must not
// leave an OpenMP region.

#include <cstddef>
#include <exception>

namespace pdem::damper {

template <class Body>
void parallel_for(std::size_t count, const Body& body) {
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic)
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
