// SPDX-License-Identifier: MIT
#include "model_output.hpp"

#include <cstdio>
#include <sstream>

#include "csv_header.hpp"
#include "sdof.hpp"

namespace pdem::damper {

nlohmann::json model_point_json(const ZeroRestitutionPoint& p) {
  return {{"f", p.f},
          {"z_amp", p.z_amp},
          {"z_amp_cycle_mean", p.z_amp_cycle_mean},
          {"E_imp", p.E_imp},
          {"E_dashpot", p.E_dashpot},
          {"W_base", p.W_base},
          {"stored_change", p.stored_change},
          {"energy_residual", p.energy_residual},
          {"impacts_floor", p.impacts_floor},
          {"impacts_ceiling", p.impacts_ceiling},
          {"period", p.period},
          {"cycles", p.cycles},
          {"transient_cycles", p.transient_cycles}};
}

std::string model_points_csv(const std::vector<ZeroRestitutionPoint>& points) {
  std::ostringstream s;
  s << csv_header({"f", "z_amp", "z_amp_cycle_mean", "E_imp", "E_dashpot", "W_base", "stored_change",
                   "energy_residual", "impacts_floor", "impacts_ceiling", "period", "cycles", "transient_cycles"});
  for (const ZeroRestitutionPoint& p : points) {
    char line[512];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%lld,%lld\n", p.f,
                  p.z_amp, p.z_amp_cycle_mean, p.E_imp, p.E_dashpot, p.W_base, p.stored_change, p.energy_residual,
                  p.impacts_floor, p.impacts_ceiling, p.period, static_cast<long long>(p.cycles),
                  static_cast<long long>(p.transient_cycles));
    s << line;
  }
  return s.str();
}

nlohmann::json sdof_json(const Scene& s, const std::vector<double>& frequencies) {
  const double grains = static_cast<double>(s.grains.count) * s.grain_mass();
  nlohmann::json rows = nlohmann::json::array();
  for (const double f : frequencies) {
    const double empty = sdof_amplitude_ratio(s.enclosure.mass, s.enclosure.spring, s.enclosure.dashpot, f);
    const double corrected = sdof_amplitude_ratio(s.enclosure.mass + grains, s.enclosure.spring, s.enclosure.dashpot, f);
    rows.push_back({{"f", f}, {"ratio_empty", empty}, {"z_amp_empty", empty * s.drive.amplitude},
                    {"ratio_mass_corrected", corrected}, {"z_amp_mass_corrected", corrected * s.drive.amplitude}});
  }
  return {{"natural_frequency_empty", sdof_natural_frequency(s.enclosure.mass, s.enclosure.spring)},
          {"natural_frequency_mass_corrected", sdof_natural_frequency(s.enclosure.mass + grains, s.enclosure.spring)},
          {"points", rows}};
}

std::string sdof_csv(const nlohmann::json& sdof) {
  const char* fields[5] = {"f", "ratio_empty", "z_amp_empty", "ratio_mass_corrected", "z_amp_mass_corrected"};
  std::string csv = csv_header({fields[0], fields[1], fields[2], fields[3], fields[4]});
  for (const nlohmann::json& p : sdof.at("points")) {
    char line[160];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", p.at(fields[0]).get<double>(),
                  p.at(fields[1]).get<double>(), p.at(fields[2]).get<double>(), p.at(fields[3]).get<double>(),
                  p.at(fields[4]).get<double>());
    csv += line;
  }
  return csv;
}

}  // namespace pdem::damper
