// SPDX-License-Identifier: MIT
#pragma once
// pdem merge: the shards of one sweep (pdem sweep --shard K/N, one folder's
// sweep.json each) put back together into the unsharded sweep's output.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "output.hpp"

namespace pdem::damper {

struct MergedSweep {
  nlohmann::json document;         // sweep.json: the shards' meta without meta.shard, every point in index order
  std::vector<SweepPoint> points;  // the same points, for sweep.csv
};

// Reads FOLDER/sweep.json of each folder and checks that they are the N
// shares of one sweep: the same document apart from meta.shard and the
// points, every share K of 1..N once, and every point index 0 to
// points_total - 1 once, in its own share. The points' keys are rebuilt from
// meta.sweep.cases as written (a JSON number does not keep its text), so the
// CSV equals the unsharded sweep's. Throws SceneError naming the problem.
MergedSweep merge_shards(const std::vector<std::string>& folders);

// The same for the shards of a resonance sweep (pdem sweep --resonance
// --shard K/N, FOLDER/resonance.json): the merged document, its cases in
// index order.
nlohmann::json merge_resonance_shards(const std::vector<std::string>& folders);

}  // namespace pdem::damper
