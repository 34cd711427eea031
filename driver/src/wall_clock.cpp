// SPDX-License-Identifier: MIT
#include "wall_clock.hpp"

#include <chrono>
#include <sstream>

namespace pdem::damper {
namespace {

// Initialised before main, so the budget covers reading the scene and settling too.
const std::chrono::steady_clock::time_point program_start = std::chrono::steady_clock::now();

}  // namespace

double wall_clock_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - program_start).count();
}

void check_wall_time(double limit, const char* remedy) {
  if (limit <= 0.0) return;
  const double elapsed = wall_clock_seconds();
  if (elapsed <= limit) return;
  std::ostringstream s;
  s << "the run was stopped after " << elapsed << " s of wall-clock time, more than run.max_wall_time = " << limit
    << " s: raise run.max_wall_time (0: no limit), or " << remedy;
  throw WallTimeExceeded(s.str());
}

}  // namespace pdem::damper
