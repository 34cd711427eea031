// SPDX-License-Identifier: MIT
#include "output.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <variant>

#include "csv_header.hpp"
#include "scene.hpp"

namespace pdem::damper {
namespace {

// The columns, in order: DESIGN.md's result fields, then pdem's additions.
// Each names its field, so that a point can be written and read back.
using Field = std::variant<double PointResult::*, std::int64_t PointResult::*, bool PointResult::*,
                           std::string PointResult::*>;
struct Column {
  const char* name;
  Field field;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"f", &PointResult::f},
      {"z_amp", &PointResult::z_amp},
      {"z_amp_std", &PointResult::z_amp_std},
      {"cycles", &PointResult::cycles},
      {"converged", &PointResult::converged},
      {"E_coll", &PointResult::E_coll},
      {"E_fric", &PointResult::E_fric},
      {"E_coll_wall", &PointResult::E_coll_wall},
      {"E_fric_wall", &PointResult::E_fric_wall},
      {"E_dashpot", &PointResult::E_dashpot},
      {"W_base", &PointResult::W_base},
      {"ledger_residual", &PointResult::ledger_residual},
      {"steps", &PointResult::steps},
      {"dt", &PointResult::dt},
      {"wall_s", &PointResult::wall_s},
      {"z_amp_empty", &PointResult::z_amp_empty},
      {"z_amp_mass_corrected", &PointResult::z_amp_mass_corrected},
      {"measured_cycles", &PointResult::measured_cycles},
      {"W_grains", &PointResult::W_grains},
      {"stored_change", &PointResult::stored_change},
      {"stored_change_ratio", &PointResult::stored_change_ratio},
      {"M_eff", &PointResult::M_eff},
      {"M_loss", &PointResult::M_loss},
      {"bed_height", &PointResult::bed_height},
      {"bed_surface", &PointResult::bed_surface},
      {"settled", &PointResult::settled},
      {"ledger_residual_ratio", &PointResult::ledger_residual_ratio},
      {"stationarity", &PointResult::stationarity},
      {"stationarity_reason", &PointResult::stationarity_reason},
      {"start", &PointResult::start},
      {"E_grains", &PointResult::E_grains},
      {"z_amp_sem", &PointResult::z_amp_sem},
      {"E_grains_sem", &PointResult::E_grains_sem},
      {"E_coll_sem", &PointResult::E_coll_sem},
      {"E_fric_sem", &PointResult::E_fric_sem},
      {"E_coll_wall_sem", &PointResult::E_coll_wall_sem},
      {"E_fric_wall_sem", &PointResult::E_fric_wall_sem},
      {"E_dashpot_sem", &PointResult::E_dashpot_sem},
      {"W_base_sem", &PointResult::W_base_sem},
      {"W_grains_sem", &PointResult::W_grains_sem},
      {"z_amp_tau", &PointResult::z_amp_tau},
      {"z_amp_transient", &PointResult::z_amp_transient},
      {"E_grains_transient", &PointResult::E_grains_transient},
      {"stored_trend", &PointResult::stored_trend},
      {"stored_trend_sem", &PointResult::stored_trend_sem},
  };
  return c;
}

// %.17g reads back as the same double, as nlohmann's JSON numbers do.
std::string format_number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

nlohmann::json point_json(const SweepPoint& point) {
  nlohmann::json j;
  j["index"] = point.index;
  for (const auto& [key, value] : point.grid) j[key] = nlohmann::json::parse(value, nullptr, false).is_discarded()
                                                            ? nlohmann::json(value)
                                                            : nlohmann::json::parse(value);
  const bool failed = !point.error.empty();
  for (const Column& c : columns())
    std::visit(
        [&](auto field) {
          const auto v = point.result.*field;
          if (failed && std::string_view(c.name) != "f")
            j[c.name] = nullptr;  // not measured
          else if constexpr (std::is_same_v<decltype(v), const double>)
            j[c.name] = std::isfinite(v) ? nlohmann::json(v) : nullptr;
          else
            j[c.name] = v;
        },
        c.field);
  j["error"] = failed ? nlohmann::json(point.error) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json resolved_scene_json(const Scene& s) {
  return {{"grains", {{"count", s.grains.count}, {"diameter", s.grains.diameter}, {"mass", s.grains.mass},
                      {"density", s.grains.density}, {"total_mass", s.grains.total_mass}, {"seed", s.grains.seed}}},
          {"contact", {{"kn", s.contact.kn}, {"young", s.contact.young}, {"poisson", s.contact.poisson},
                       {"kn_scaling", s.contact.kn_scaling}, {"gamma_n", s.contact.gamma_n},
                       {"gamma_t", s.contact.gamma_t}, {"mu", s.contact.mu}, {"clamp", s.contact.clamp},
                       {"onset_correction", s.contact.onset_correction},
                       {"torque_arm", s.contact.torque_arm == TorqueArm::radius ? "radius" : "contact_point"}}},
          {"enclosure", {{"mass", s.enclosure.mass}, {"side", s.enclosure.side}, {"height", s.enclosure.height},
                         {"spring", s.enclosure.spring}, {"dashpot", s.enclosure.dashpot}}},
          {"drive", {{"mode", s.drive.mode}, {"amplitude", s.drive.amplitude}, {"frequency", s.drive.frequency}}},
          {"world", {{"gravity", s.world.gravity}}},
          {"run", {{"dt", s.run.dt > 0.0 ? nlohmann::json(s.run.dt) : nlohmann::json("auto")},
                   {"accuracy", s.run.accuracy},
                   {"settle_energy", s.run.settle_energy}, {"settle_max_time", s.run.settle_max_time},
                   {"tolerance", s.run.tolerance}, {"block_cycles", s.run.block_cycles},
                   {"max_cycles", s.run.max_cycles}, {"max_steps", s.run.max_steps},
                   {"max_wall_time", s.run.max_wall_time}, {"ledger", s.run.ledger},
                   {"threads", s.run.threads}, {"instruction_set", s.run.instruction_set},
                   {"start", s.run.start}}}};
}

nlohmann::json grains_json(const Scene& scene) {
  return {{"diameter", scene.grain_diameter()},
          {"mass", scene.grain_mass()},
          {"total_mass", static_cast<double>(scene.grains.count) * scene.grain_mass()},
          {"kn", scene.hertz_stiffness()},
          {"kn_rule", scene.stiffness_rule()}};
}

SweepPoint point_from_json(const nlohmann::json& j) {
  SweepPoint point;
  // get<std::size_t>() would read -1 as 2^64 - 1 and 1.5 as 1.
  if (!j.at("index").is_number_unsigned())
    throw SceneError("a point's index must be a whole number from 0 (got " + j.at("index").dump().substr(0, 64) + ")");
  point.index = j.at("index").get<std::size_t>();
  // A failed point holds only its frequency. (Results written before the
  // field existed have no "error": measured points.)
  if (j.contains("error") && !j.at("error").is_null()) {
    point.error = j.at("error").get<std::string>();
    point.result.f = j.at("f").get<double>();
    return point;
  }
  for (const Column& c : columns())
    std::visit(
        [&](auto field) {
          auto& v = point.result.*field;
          const nlohmann::json& value = j.at(c.name);
          // JSON has no NaN: point_json writes non-finite numbers as null.
          if constexpr (std::is_same_v<decltype(v), double&>) v = value.is_null() ? std::nan("") : value.get<double>();
          else v = value.get<std::remove_reference_t<decltype(v)>>();
        },
        c.field);
  return point;
}

std::string points_csv(const std::vector<SweepPoint>& points) {
  std::vector<std::string> names{"index"};
  if (!points.empty())
    for (const auto& [key, value] : points.front().grid) names.push_back(key);
  for (const Column& c : columns()) names.push_back(c.name);
  names.push_back("error");
  std::ostringstream s;
  s << csv_header(names);
  for (const SweepPoint& p : points) {
    const bool failed = !p.error.empty();
    s << p.index;
    for (const auto& [key, value] : p.grid) s << "," << value;
    for (const Column& c : columns())
      std::visit(
          [&](auto field) {
            const auto v = p.result.*field;
            s << ",";
            if (failed && std::string_view(c.name) != "f") return;  // not measured: an empty field
            if constexpr (std::is_same_v<decltype(v), const double>) s << format_number(v);
            else if constexpr (std::is_same_v<decltype(v), const bool>) s << (v ? "true" : "false");
            else if constexpr (std::is_same_v<decltype(v), const std::string>) s << csv_text(v);
            else s << v;
          },
          c.field);
    s << "," << (failed ? csv_text(p.error) : std::string()) << "\n";
  }
  return s.str();
}

std::string cycles_csv(const PointResult& point) {
  std::ostringstream s;
  s << csv_header({"cycle", "z_amp", "E_coll", "E_fric", "E_coll_wall", "E_fric_wall", "E_dashpot", "W_base",
                   "W_grains", "stored", "grains_stored"});
  std::int64_t cycle = 0;
  for (const CycleRecord& c : point.per_cycle) {
    s << ++cycle;
    for (const double v : {c.z_amp, c.E_coll, c.E_fric, c.E_coll_wall, c.E_fric_wall, c.E_dashpot, c.W_base,
                           c.W_grains, c.stored, c.grains_stored})
      s << "," << format_number(v);
    s << "\n";
  }
  return s.str();
}

}  // namespace pdem::damper
