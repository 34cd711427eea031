// SPDX-License-Identifier: MIT
#include "parallel_for.hpp"

#include <algorithm>
#include <omp.h>

namespace pdem::damper {

int worker_threads(int requested) {
  const int processors = std::max(1, omp_get_num_procs());
  return std::clamp(requested > 0 ? requested : omp_get_max_threads(), 1, processors);
}

}  // namespace pdem::damper
