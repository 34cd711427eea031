// SPDX-License-Identifier: MIT
#include "csv_header.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "scene.hpp"

namespace pdem::damper {

std::string field_unit(const std::string& name) {
  // Every column of run.csv, sweep.csv, resonance.csv, trace.csv and model.csv.
  static const std::map<std::string, std::string> units = {
      // points (output.cpp)
      {"index", "-"}, {"f", "Hz"}, {"z_amp", "m"}, {"z_amp_std", "m"}, {"cycles", "-"}, {"converged", "-"},
      {"E_coll", "J/cycle"}, {"E_fric", "J/cycle"}, {"E_coll_wall", "J/cycle"}, {"E_fric_wall", "J/cycle"},
      {"E_dashpot", "J/cycle"}, {"W_base", "J/cycle"}, {"W_grains", "J/cycle"}, {"ledger_residual", "J"},
      {"steps", "-"}, {"dt", "s"}, {"wall_s", "s"}, {"z_amp_empty", "m"}, {"z_amp_mass_corrected", "m"},
      {"measured_cycles", "-"}, {"stored_change", "J/cycle"}, {"stored_change_ratio", "-"}, {"M_eff", "kg"},
      {"M_loss", "kg"}, {"bed_height", "m"}, {"bed_surface", "m"}, {"settled", "-"},
      {"ledger_residual_ratio", "-"}, {"error", "-"}, {"stationarity", "-"}, {"stationarity_reason", "-"},
      {"start", "-"}, {"E_grains", "J/cycle"}, {"z_amp_sem", "m"}, {"E_grains_sem", "J/cycle"},
      {"E_coll_sem", "J/cycle"}, {"E_fric_sem", "J/cycle"}, {"E_coll_wall_sem", "J/cycle"},
      {"E_fric_wall_sem", "J/cycle"}, {"E_dashpot_sem", "J/cycle"}, {"W_base_sem", "J/cycle"},
      {"W_grains_sem", "J/cycle"}, {"z_amp_tau", "cycles"}, {"z_amp_transient", "m"},
      {"E_grains_transient", "J/cycle"}, {"stored_trend", "J/cycle"}, {"stored_trend_sem", "J/cycle"},
      // per-cycle series (pdem run's cycles.csv)
      {"cycle", "-"}, {"stored", "J"}, {"grains_stored", "J"},
      // resonance searches (resonance_run.cpp)
      {"f_r", "Hz"}, {"f_r_uncertainty", "Hz"}, {"z_r", "m"}, {"z_r_std", "m"}, {"resolved", "-"},
      {"E_grains_r", "J/cycle"}, {"E_grains_r_std", "J/cycle"},
      {"noise_limited", "-"}, {"evaluations", "-"}, {"clearance", "m"}, {"clearance_source", "-"},
      // the zero-restitution model (model_output.cpp)
      {"z_amp_cycle_mean", "m"}, {"E_imp", "J/cycle"}, {"energy_residual", "J"}, {"impacts_floor", "1/cycle"},
      {"impacts_ceiling", "1/cycle"}, {"period", "cycles"}, {"transient_cycles", "-"},
      // the linear oscillators (pdem model sdof)
      {"ratio_empty", "-"}, {"ratio_mass_corrected", "-"},
      // traces (trace.cpp)
      {"t", "s"}, {"base", "m"}, {"floor", "m"}, {"ceiling", "m"}, {"grain_top", "m"}, {"grain_bottom", "m"},
      {"grain_centre_of_mass", "m"},
  };
  if (name.find('.') != std::string::npos) return scene_key_unit(name);
  const auto found = units.find(name);
  if (found == units.end()) throw std::logic_error("pdem: no unit is recorded for the output field '" + name + "'");
  return found->second;
}

std::string csv_text(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string csv_header(const std::vector<std::string>& names) {
  std::string header;
  for (std::size_t k = 0; k < names.size(); ++k) header += (k > 0 ? "," : "") + names[k];
  field_units(names);  // a column without a recorded unit is a bug, caught where the file is made
  return header + "\n";
}

nlohmann::json field_units(const std::vector<std::string>& names) {
  nlohmann::json units = nlohmann::json::object();
  for (const std::string& name : names) units[name] = field_unit(name);
  return units;
}

nlohmann::json csv_units(const std::string& csv) {
  std::vector<std::string> names;
  const std::string header = csv.substr(0, csv.find('\n'));
  for (std::size_t start = 0; start <= header.size();) {
    const std::size_t comma = std::min(header.find(',', start), header.size());
    names.push_back(header.substr(start, comma - start));
    start = comma + 1;
  }
  return field_units(names);
}

}  // namespace pdem::damper
