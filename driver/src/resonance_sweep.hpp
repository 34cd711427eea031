// SPDX-License-Identifier: MIT
#pragma once
// pdem sweep --resonance: one resonance search (resonance_run.hpp) per case
// of a sweep instead of a frequency list, the shard's cases only; and its
// CSV, one row per case, made from the JSON so that a merge of shards
// writes the same file.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "resonance_run.hpp"
#include "sweep.hpp"

namespace pdem::damper {

// Called after each case's search with (cases done, cases in the shard, the case's JSON).
using CaseReport = std::function<void(std::size_t, std::size_t, const nlohmann::json&)>;

// The "cases" array of resonance.json: per case of the shard, in index
// order, its index, its keys and resonance_json's fields.
nlohmann::json run_resonance_sweep(const std::vector<SweepCase>& cases, const ResonanceOptions& options,
                                   const Shard& shard, const CaseReport& report = {});

// resonance.csv: index, the case's keys as written (meta.sweep.cases), then
// every other field of the case but its points, in name order.
std::string resonance_csv(const nlohmann::json& document);

}  // namespace pdem::damper
