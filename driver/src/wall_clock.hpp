// SPDX-License-Identifier: MIT
#pragma once
// run.max_wall_time: a bound on a command's wall-clock time, counted from the
// program's start. A run's cost depends on the machine, so unlike the step
// budget (run.max_steps) it cannot be refused before the run; the loops that
// take time (settling, each drive cycle, a collision) check it as they go.

#include <stdexcept>

namespace pdem::damper {

// A run stopped at run.max_wall_time: a failed run (exit 1), not bad input.
class WallTimeExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Seconds since the program started.
double wall_clock_seconds();

// Throws WallTimeExceeded, naming the key and `remedy` (what to lower),
// once more than limit seconds have passed since the program started;
// limit 0 means no limit.
void check_wall_time(double limit,
                     const char* remedy = "lower run.max_cycles, run.settle_max_time or the grains' count");

}  // namespace pdem::damper
