#include "merge.hpp"

#include <fstream>
#include <map>

#include "scene.hpp"

namespace pdem::damper {
namespace {

struct Share {
  std::string path;  // FOLDER/sweep.json
  nlohmann::json document;
  std::size_t index = 0, count = 0, points_total = 0;  // K, N and the unsharded sweep's points
  std::string name() const { return std::to_string(index) + "/" + std::to_string(count); }
};

Share read_share(const std::string& folder) {
  Share share;
  share.path = folder + "/sweep.json";
  std::ifstream in(share.path);
  if (!in) throw SceneError("cannot read " + share.path);
  share.document = nlohmann::json::parse(in, nullptr, false);
  if (share.document.is_discarded()) throw SceneError(share.path + " is not a JSON document");
  try {
    const nlohmann::json& shard = share.document.at("meta").at("shard");
    share.index = shard.at("K").get<std::size_t>();
    share.count = shard.at("N").get<std::size_t>();
    share.points_total = shard.at("points_total").get<std::size_t>();
    if (!share.document.at("points").is_array()) throw SceneError(share.path + ": points must be an array");
  } catch (const nlohmann::json::exception&) {
    throw SceneError(share.path +
                     " is not a shard of a sweep (no meta.shard with K, N and points_total, or no "
                     "points; pdem sweep --shard K/N writes them)");
  }
  if (share.index < 1 || share.index > share.count)
    throw SceneError(share.path + ": meta.shard " + share.name() + " needs 1 <= K <= N");
  return share;
}

// What all shares of one sweep have in common: the document without its
// points, and its meta without the shard.
nlohmann::json common_part(nlohmann::json document) {
  document.erase("points");
  document["meta"].erase("shard");
  return document;
}

}  // namespace

MergedSweep merge_shards(const std::vector<std::string>& folders) {
  std::vector<Share> shares;
  for (const std::string& folder : folders) shares.push_back(read_share(folder));
  if (shares.empty()) throw SceneError("pdem merge needs the folders of a sweep's shards");
  const Share& first = shares.front();
  MergedSweep merged{common_part(first.document), {}};
  std::map<std::size_t, const Share*> by_index;
  for (const Share& share : shares) {
    if (share.count != first.count || share.points_total != first.points_total)
      throw SceneError(share.path + " is shard " + share.name() + " of " + std::to_string(share.points_total) +
                       " points and " + first.path + " shard " + first.name() + " of " +
                       std::to_string(first.points_total) + ": not shares of one sweep");
    const nlohmann::json difference = nlohmann::json::diff(merged.document, common_part(share.document));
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

  // Point k is case k / F at frequency k % F (run_sweep).
  std::size_t frequencies = 0;
  nlohmann::json cases;
  try {
    frequencies = merged.document.at("meta").at("sweep").at("frequencies").size();
    cases = merged.document.at("meta").at("sweep").at("cases");
  } catch (const nlohmann::json::exception&) {
    throw SceneError(first.path + " has no meta.sweep with the frequencies and cases of the sweep");
  }
  if (cases.size() * frequencies != first.points_total)
    throw SceneError(first.path + ": meta.sweep has " + std::to_string(cases.size()) + " cases of " +
                     std::to_string(frequencies) + " frequencies, not the " + std::to_string(first.points_total) +
                     " points of meta.shard");
  std::vector<SweepPoint> points(first.points_total);
  std::vector<const Share*> owner(first.points_total, nullptr);
  for (const Share& share : shares) {
    for (const nlohmann::json& j : share.document.at("points")) {
      SweepPoint point;
      try {
        point = point_from_json(j);
        if (point.index < first.points_total)
          point.grid =
              cases.at(point.index / frequencies).at("keys").get<std::vector<std::pair<std::string, std::string>>>();
      } catch (const nlohmann::json::exception& e) {
        throw SceneError(share.path + ": a point that pdem sweep did not write (" + e.what() + ")");
      }
      const std::size_t k = point.index;
      if (k >= first.points_total)
        throw SceneError(share.path + " holds point index " + std::to_string(k) + ", beyond the sweep's " +
                         std::to_string(first.points_total) + " points");
      if (k % share.count != share.index - 1)
        throw SceneError(share.path + " (shard " + share.name() + ") holds point index " + std::to_string(k) +
                         ", which belongs to shard " + std::to_string(k % share.count + 1) + "/" +
                         std::to_string(share.count));
      if (owner[k] != nullptr)
        throw SceneError("point index " + std::to_string(k) + " is given twice: in " + owner[k]->path + " and " +
                         share.path);
      owner[k] = &share;
      points[k] = point;
    }
  }
  for (std::size_t k = 0; k < first.points_total; ++k)
    if (owner[k] == nullptr)
      throw SceneError("point index " + std::to_string(k) + " is missing from " +
                       by_index.at(k % first.count + 1)->path);
  merged.document["points"] = nlohmann::json::array();
  for (const SweepPoint& p : points) merged.document["points"].push_back(point_json(p));
  merged.points = points;
  return merged;
}

}  // namespace pdem::damper
