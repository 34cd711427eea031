// SPDX-License-Identifier: MIT
#include "merge.hpp"

#include <fstream>
#include <map>

#include "scene.hpp"

namespace pdem::damper {
namespace {

struct Share {
  std::string path;  // FOLDER/sweep.json or FOLDER/resonance.json
  nlohmann::json document;
  std::size_t index = 0, count = 0, total = 0;  // K, N and the unsharded sweep's points (or cases)
  std::string name() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// A share of a sweep (file sweep.json, items "points", meta.shard.points_total)
// or of a resonance sweep (resonance.json, "cases", meta.shard.cases_total).
struct ShareKind {
  const char* file;
  const char* items;
  const char* total;
};
constexpr ShareKind sweep_share{"sweep.json", "points", "points_total"};
constexpr ShareKind resonance_share{"resonance.json", "cases", "cases_total"};

Share read_share(const std::string& folder, const ShareKind& kind) {
  Share share;
  share.path = folder + "/" + kind.file;
  std::ifstream in(share.path);
  if (!in) throw SceneError("cannot read " + share.path);
  share.document = nlohmann::json::parse(in, nullptr, false);
  if (share.document.is_discarded()) throw SceneError(share.path + " is not a JSON document");
  try {
    const nlohmann::json& shard = share.document.at("meta").at("shard");
    share.index = shard.at("K").get<std::size_t>();
    share.count = shard.at("N").get<std::size_t>();
    share.total = shard.at(kind.total).get<std::size_t>();
    if (!share.document.at(kind.items).is_array()) throw SceneError(share.path + ": " + kind.items + " must be an array");
  } catch (const nlohmann::json::exception&) {
    throw SceneError(share.path + " is not a shard of a sweep (no meta.shard with K, N and " + kind.total + ", or no " +
                     kind.items + "; pdem sweep --shard K/N writes them)");
  }
  if (share.index < 1 || share.index > share.count)
    throw SceneError(share.path + ": meta.shard " + share.name() + " needs 1 <= K <= N");
  return share;
}

// What all shares of one sweep have in common: the document without its
// items, and its meta without the shard and without the number of points
// each share ran side by side (which changes no result).
nlohmann::json common_part(nlohmann::json document, const ShareKind& kind) {
  document.erase(kind.items);
  nlohmann::json& meta = document["meta"];
  meta.erase("shard");
  if (meta.contains("threads") && meta["threads"].is_object()) meta["threads"].erase("points");
  return document;
}

// Reads the shares and checks that they are the N shares of one sweep, each
// once; returns them and their common part.
std::pair<std::vector<Share>, nlohmann::json> read_shares(const std::vector<std::string>& folders,
                                                          const ShareKind& kind) {
  std::vector<Share> shares;
  for (const std::string& folder : folders) shares.push_back(read_share(folder, kind));
  if (shares.empty()) throw SceneError("pdem merge needs the folders of a sweep's shards");
  const Share& first = shares.front();
  nlohmann::json common = common_part(first.document, kind);
  std::map<std::size_t, const Share*> by_index;
  for (const Share& share : shares) {
    if (share.count != first.count || share.total != first.total)
      throw SceneError(share.path + " is shard " + share.name() + " of " + std::to_string(share.total) + " " +
                       kind.items + " and " + first.path + " shard " + first.name() + " of " +
                       std::to_string(first.total) + ": not shares of one sweep");
    const nlohmann::json difference = nlohmann::json::diff(common, common_part(share.document, kind));
    if (!difference.empty())
      throw SceneError(share.path + " and " + first.path + " are not shares of one sweep: they differ at " +
                       difference.front().value("path", std::string("/")));
    if (const auto [at, added] = by_index.emplace(share.index, &share); !added)
      throw SceneError("shard " + share.name() + " is given twice: " + at->second->path + " and " + share.path);
  }
  for (std::size_t k = 1; k <= first.count; ++k)
    if (!by_index.contains(k))
      throw SceneError("shard " + std::to_string(k) + "/" + std::to_string(first.count) +
                       " is missing: give all the sweep's shares");
  return {std::move(shares), std::move(common)};
}

// Checks that item index k may come from share s and has not come before.
void claim(std::vector<const Share*>& owner, std::size_t k, const Share& share, const char* items) {
  const std::string item = std::string(items) == "points" ? "point" : "case";
  if (k >= owner.size())
    throw SceneError(share.path + " holds " + item + " index " + std::to_string(k) + ", beyond the sweep's " +
                     std::to_string(owner.size()) + " " + items);
  if (k % share.count != share.index - 1)
    throw SceneError(share.path + " (shard " + share.name() + ") holds " + item + " index " + std::to_string(k) +
                     ", which belongs to shard " + std::to_string(k % share.count + 1) + "/" +
                     std::to_string(share.count));
  if (owner[k] != nullptr)
    throw SceneError(item + " index " + std::to_string(k) + " is given twice: in " + owner[k]->path + " and " +
                     share.path);
  owner[k] = &share;
}

void check_complete(const std::vector<const Share*>& owner, const std::vector<Share>& shares, const char* items) {
  for (std::size_t k = 0; k < owner.size(); ++k)
    if (owner[k] == nullptr)
      throw SceneError(std::string(std::string(items) == "points" ? "point" : "case") + " index " + std::to_string(k) +
                       " is missing from the shard " + std::to_string(k % shares.front().count + 1) + "/" +
                       std::to_string(shares.front().count));
}

}  // namespace

MergedSweep merge_shards(const std::vector<std::string>& folders) {
  auto [shares, common] = read_shares(folders, sweep_share);
  const Share& first = shares.front();
  MergedSweep merged{common, {}};

  // Point k is case k / F at frequency k % F (run_sweep).
  std::size_t frequencies = 0;
  nlohmann::json cases;
  try {
    frequencies = merged.document.at("meta").at("sweep").at("frequencies").size();
    cases = merged.document.at("meta").at("sweep").at("cases");
  } catch (const nlohmann::json::exception&) {
    throw SceneError(first.path + " has no meta.sweep with the frequencies and cases of the sweep");
  }
  if (cases.size() * frequencies != first.total)
    throw SceneError(first.path + ": meta.sweep has " + std::to_string(cases.size()) + " cases of " +
                     std::to_string(frequencies) + " frequencies, not the " + std::to_string(first.total) +
                     " points of meta.shard");
  std::vector<SweepPoint> points(first.total);
  std::vector<const Share*> owner(first.total, nullptr);
  for (const Share& share : shares) {
    for (const nlohmann::json& j : share.document.at("points")) {
      SweepPoint point;
      try {
        point = point_from_json(j);
        if (point.index < first.total)
          point.grid =
              cases.at(point.index / frequencies).at("keys").get<std::vector<std::pair<std::string, std::string>>>();
      } catch (const nlohmann::json::exception& e) {
        throw SceneError(share.path + ": a point that pdem sweep did not write (" + e.what() + ")");
      }
      claim(owner, point.index, share, "points");
      points[point.index] = point;
    }
  }
  check_complete(owner, shares, "points");
  merged.document["points"] = nlohmann::json::array();
  for (const SweepPoint& p : points) merged.document["points"].push_back(point_json(p));
  merged.points = points;
  return merged;
}


nlohmann::json merge_resonance_shards(const std::vector<std::string>& folders) {
  auto [shares, merged] = read_shares(folders, resonance_share);
  const std::size_t total = shares.front().total;
  std::vector<nlohmann::json> cases(total);
  std::vector<const Share*> owner(total, nullptr);
  for (const Share& share : shares)
    for (const nlohmann::json& c : share.document.at("cases")) {
      if (!c.contains("index") || !c.at("index").is_number_unsigned())
        throw SceneError(share.path + ": a case without its index (pdem sweep --resonance writes one)");
      const auto k = c.at("index").get<std::size_t>();
      claim(owner, k, share, "cases");
      cases[k] = c;
    }
  check_complete(owner, shares, "cases");
  merged["cases"] = cases;
  return merged;
}

}  // namespace pdem::damper
