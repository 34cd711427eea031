#include "model_output.hpp"

#include <cstdio>
#include <sstream>

#include "csv_header.hpp"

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

}  // namespace pdem::damper
