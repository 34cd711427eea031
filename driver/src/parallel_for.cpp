// SPDX-License-Identifier: MIT
#include "parallel_for.hpp"

#include <omp.h>

#include "pdem/threads.hpp"

namespace pdem::damper {

int worker_threads(int requested) {
  return startable_threads(requested > 0 ? requested : omp_get_max_threads(), processors());
}

}  // namespace pdem::damper
