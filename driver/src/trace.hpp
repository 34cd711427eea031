// SPDX-License-Identifier: MIT
#pragma once
// Time series of the damper in its stationary state (paper Fig. 2b-d): floor
// and ceiling heights, the uppermost and lowermost grain centres, and the
// grains' centre of mass.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "damper.hpp"
#include "scene.hpp"

namespace pdem::damper {

struct TraceSample {
  double t, base, floor, ceiling, grain_top, grain_bottom, grain_centre_of_mass;
};

struct Trace {
  double f;
  double transient_cycles;  // cycles run to reach the stationary state before recording
  bool converged;
  std::vector<TraceSample> samples;
};

// Settles, drives until stationary, then records `cycles` cycles at
// `samples_per_cycle` samples each; `observer`, if given, sees the damper at
// the recording's start and after every `every`-th of its steps (0: 20
// times a cycle), for trajectory frames.
Trace record_trace(const Scene& scene, double frequency, int cycles, int samples_per_cycle = 200,
                   const std::function<void(Damper&)>& observer = {}, std::int64_t every = 0);

std::string trace_csv(const Trace& trace);

// The trace as `pdem trace --json` prints it, less its meta: f, converged,
// transient_cycles and the samples as columns (t, base, floor, ...).
nlohmann::json trace_json(const Trace& trace);

}  // namespace pdem::damper
