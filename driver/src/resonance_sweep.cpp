// SPDX-License-Identifier: MIT
#include "resonance_sweep.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "csv_header.hpp"
#include "pdem/error.hpp"

namespace pdem::damper {

nlohmann::json run_resonance_sweep(const std::vector<SweepCase>& cases, const ResonanceOptions& options,
                                   const Shard& shard, const CaseReport& report) {
  std::vector<std::size_t> mine;
  for (std::size_t c = 0; c < cases.size(); ++c)
    if (shard.holds(c)) mine.push_back(c);
  nlohmann::json out = nlohmann::json::array();
  for (const std::size_t c : mine) {
    nlohmann::json j;
    try {
      j = resonance_json(scene_resonance(cases[c].scene, options));
      j["error"] = nullptr;
    } catch (const pdem::Error& e) {
      // A failed run fails its case alone; bad input (and anything else) ends the sweep.
      if (e.kind() == ErrorKind::invalid_argument) throw;
      std::ostringstream name;
      name << "sweep case " << c << " (";
      for (std::size_t k = 0; k < cases[c].keys.size(); ++k)
        name << (k ? ", " : "") << cases[c].keys[k].first << " = " << cases[c].keys[k].second;
      name << "): " << e.what();
      j = {{"error", name.str()}};
    }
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
    // The fields of a searched case (a failed one holds only its error).
    const nlohmann::json* searched = &cases.front();
    for (const nlohmann::json& c : cases)
      if (c.contains("f_r")) {
        searched = &c;
        break;
      }
    for (const auto& [name, value] : searched->items())
      if (name != "points" && name != "index" && !skip.contains(name) && !value.is_structured()) fields.push_back(name);
  }
  std::vector<std::string> names{"index"};
  names.insert(names.end(), keys.begin(), keys.end());
  names.insert(names.end(), fields.begin(), fields.end());
  s << csv_header(names);
  for (const nlohmann::json& c : cases) {
    const std::size_t index = c.at("index").get<std::size_t>();
    s << index;
    for (const auto& pair : written.at(index).at("keys")) s << "," << pair.at(1).get<std::string>();
    const bool failed = c.contains("error") && !c.at("error").is_null();
    for (const auto& f : fields) {
      const nlohmann::json& v = c.contains(f) ? c.at(f) : nlohmann::json(nullptr);
      s << ",";
      if (failed && f != "error") continue;  // not searched: an empty field, as a failed sweep point's
      if (v.is_boolean()) s << (v.get<bool>() ? "true" : "false");
      else if (v.is_number_integer() || v.is_number_unsigned()) s << v.dump();
      else if (v.is_number()) {
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", v.get<double>());
        s << b;
      } else if (v.is_string()) s << csv_text(v.get<std::string>());
      else if (f != "error") s << "nan";  // null; a searched case's error is empty
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace pdem::damper
