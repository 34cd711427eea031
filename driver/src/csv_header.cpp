// SPDX-License-Identifier: MIT
#include "csv_header.hpp"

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
  std::string header, unit_line;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) header += ',', unit_line += ',';
    header += names[k];
    unit_line += field_unit(names[k]);
  }
  return header + "\n" + unit_line + "\n";
}

}  // namespace pdem::damper
