#include "output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace pdem::damper {
namespace {

// The columns, in order: DESIGN.md's result fields, then pdem's additions.
struct Column {
  const char* name;
  double (*value)(const PointResult&);
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"f", [](const PointResult& r) { return r.f; }},
      {"z_amp", [](const PointResult& r) { return r.z_amp; }},
      {"z_amp_std", [](const PointResult& r) { return r.z_amp_std; }},
      {"cycles", [](const PointResult& r) { return static_cast<double>(r.cycles); }},
      {"converged", [](const PointResult& r) { return r.converged ? 1.0 : 0.0; }},
      {"E_coll", [](const PointResult& r) { return r.E_coll; }},
      {"E_fric", [](const PointResult& r) { return r.E_fric; }},
      {"E_coll_wall", [](const PointResult& r) { return r.E_coll_wall; }},
      {"E_fric_wall", [](const PointResult& r) { return r.E_fric_wall; }},
      {"E_dashpot", [](const PointResult& r) { return r.E_dashpot; }},
      {"W_base", [](const PointResult& r) { return r.W_base; }},
      {"ledger_residual", [](const PointResult& r) { return r.ledger_residual; }},
      {"steps", [](const PointResult& r) { return static_cast<double>(r.steps); }},
      {"dt", [](const PointResult& r) { return r.dt; }},
      {"wall_s", [](const PointResult& r) { return r.wall_s; }},
      {"z_amp_empty", [](const PointResult& r) { return r.z_amp_empty; }},
      {"z_amp_mass_corrected", [](const PointResult& r) { return r.z_amp_mass_corrected; }},
      {"measured_cycles", [](const PointResult& r) { return static_cast<double>(r.measured_cycles); }},
      {"W_grains", [](const PointResult& r) { return r.W_grains; }},
      {"stored_change", [](const PointResult& r) { return r.stored_change; }},
      {"M_eff", [](const PointResult& r) { return r.M_eff; }},
      {"M_loss", [](const PointResult& r) { return r.M_loss; }},
      {"bed_height", [](const PointResult& r) { return r.bed_height; }},
      {"settled", [](const PointResult& r) { return r.settled ? 1.0 : 0.0; }},
  };
  return c;
}

bool is_integer_column(const std::string& name) {
  return name == "cycles" || name == "steps" || name == "measured_cycles";
}
bool is_boolean_column(const std::string& name) { return name == "converged" || name == "settled"; }

std::string format_number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

nlohmann::json point_json(const SweepPoint& point) {
  nlohmann::json j;
  for (const auto& [key, value] : point.grid) j[key] = nlohmann::json::parse(value, nullptr, false).is_discarded()
                                                            ? nlohmann::json(value)
                                                            : nlohmann::json::parse(value);
  for (const Column& c : columns()) {
    const double v = c.value(point.result);
    const std::string name = c.name;
    if (is_boolean_column(name)) j[name] = v != 0.0;
    else if (is_integer_column(name)) j[name] = static_cast<long long>(v);
    else if (std::isfinite(v)) j[name] = v;
    else j[name] = nullptr;
  }
  return j;
}

std::string points_csv(const std::vector<SweepPoint>& points) {
  std::ostringstream s;
  bool first = true;
  if (!points.empty())
    for (const auto& [key, value] : points.front().grid) s << (first ? "" : ",") << key, first = false;
  for (const Column& c : columns()) s << (first ? "" : ",") << c.name, first = false;
  s << "\n";
  for (const SweepPoint& p : points) {
    first = true;
    for (const auto& [key, value] : p.grid) s << (first ? "" : ",") << value, first = false;
    for (const Column& c : columns()) {
      const double v = c.value(p.result);
      const std::string name = c.name;
      s << (first ? "" : ",");
      first = false;
      if (is_boolean_column(name)) s << (v != 0.0 ? "true" : "false");
      else if (is_integer_column(name)) s << static_cast<long long>(v);
      else s << format_number(v);
    }
    s << "\n";
  }
  return s.str();
}

void write_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write " + temporary);
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + error.message());
  }
}

void ensure_folder(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw std::runtime_error("cannot create the output folder " + folder + (error ? ": " + error.message() : ""));
}

}  // namespace pdem::damper
