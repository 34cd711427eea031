#include "resonance_sweep.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace pdem::damper {

nlohmann::json run_resonance_sweep(const std::vector<SweepCase>& cases, const ResonanceOptions& options,
                                   const Shard& shard, const CaseReport& report) {
  std::vector<std::size_t> mine;
  for (std::size_t c = 0; c < cases.size(); ++c)
    if (shard.holds(c)) mine.push_back(c);
  nlohmann::json out = nlohmann::json::array();
  for (const std::size_t c : mine) {
    nlohmann::json j = resonance_json(scene_resonance(cases[c].scene, options));
    j["index"] = c;
    for (const auto& [key, value] : cases[c].keys) {
      const nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
      j[key] = parsed.is_discarded() ? nlohmann::json(value) : parsed;
    }
    out.push_back(j);
    if (report) report(out.size(), mine.size(), j);
  }
  return out;
}

std::string resonance_csv(const nlohmann::json& document) {
  const nlohmann::json& cases = document.at("cases");
  const nlohmann::json& written = document.at("meta").at("sweep").at("cases");
  std::ostringstream s;
  std::vector<std::string> keys, fields;
  if (!cases.empty()) {
    for (const auto& [key, value] : written.at(cases.front().at("index").get<std::size_t>()).at("keys").items())
      keys.push_back(value.at(0).get<std::string>());
    const std::set<std::string> skip(keys.begin(), keys.end());
    for (const auto& [name, value] : cases.front().items())
      if (name != "points" && name != "index" && !skip.contains(name) && !value.is_structured()) fields.push_back(name);
  }
  s << "index";
  for (const auto& k : keys) s << "," << k;
  for (const auto& f : fields) s << "," << f;
  s << "\n";
  for (const nlohmann::json& c : cases) {
    const std::size_t index = c.at("index").get<std::size_t>();
    s << index;
    for (const auto& pair : written.at(index).at("keys")) s << "," << pair.at(1).get<std::string>();
    for (const auto& f : fields) {
      const nlohmann::json& v = c.contains(f) ? c.at(f) : nlohmann::json(nullptr);
      s << ",";
      if (v.is_boolean()) s << (v.get<bool>() ? "true" : "false");
      else if (v.is_number_integer() || v.is_number_unsigned()) s << v.dump();
      else if (v.is_number()) {
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", v.get<double>());
        s << b;
      } else if (v.is_string()) s << '"' << v.get<std::string>() << '"';
      else s << "nan";
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace pdem::damper
