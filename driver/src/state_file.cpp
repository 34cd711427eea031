// SPDX-License-Identifier: MIT
#include "state_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene.hpp"

namespace pdem::damper {
namespace {

// The columns, named as OVITO's XYZ reader maps them (pos: Position, velo:
// Velocity, radius: Radius) and as ASE's reads them (momenta: its
// velocities are momenta / masses; masses: its masses).
constexpr const char* properties = "species:S:1:pos:R:3:velo:R:3:momenta:R:3:omega:R:3:radius:R:1:masses:R:1";
// pdem before the layout above: positions in the world frame, Origin at the floor, no momenta.
constexpr const char* world_frame_properties = "species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1:mass:R:1";
constexpr std::size_t max_grains = 10000000;  // grains.count's range

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// The value of key=VALUE or key="VALUE" in an extended XYZ comment line.
bool comment_value(const std::string& line, const std::string& key, std::string& value) {
  // The key at the line's start or after a space: xpdem_floor= is another key, and pdem_floor= may follow it.
  std::size_t at = line.find(key + "=");
  while (at != std::string::npos && at > 0 && line[at - 1] != ' ') at = line.find(key + "=", at + 1);
  if (at == std::string::npos) return false;
  std::size_t begin = at + key.size() + 1, end;
  if (begin < line.size() && line[begin] == '"') {
    end = line.find('"', ++begin);
    if (end == std::string::npos) return false;
  } else {
    end = line.find(' ', begin);
    if (end == std::string::npos) end = line.size();
  }
  value = line.substr(begin, end - begin);
  return true;
}

// A decimal number that is the whole of `text` and finite: std::stod took
// "-0.00108abc" as -0.00108 and "0x1" as 1.
bool finite_number(const std::string& text, double& v) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, v);
  return !text.empty() && error == std::errc{} && stop == end && std::isfinite(v);
}

}  // namespace

std::string extended_xyz(const GrainsState& s) {
  std::string out = std::to_string(s.grains.size()) + "\n";
  out += "Lattice=\"" + number(s.box.x) + " 0 0 0 " + number(s.box.y) + " 0 0 0 " + number(s.box.z) +
         "\" Origin=\"0 0 0\" Properties=" + properties + " Time=" + number(s.time) + " pdem_floor=" + number(s.floor) +
         " pdem_floor_velocity=" + number(s.floor_velocity);
  if (std::isfinite(s.frequency))
    out += " pdem_frequency=" + number(s.frequency) + " pdem_drive_phase=" + number(s.drive_phase);
  out += " pbc=\"F F F\"\n";
  for (const ParticleState& g : s.grains) {
    char line[640];
    std::snprintf(line, sizeof line,
                  "X %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  g.position.x, g.position.y, g.position.z - s.floor, g.velocity.x, g.velocity.y, g.velocity.z,
                  g.mass * g.velocity.x, g.mass * g.velocity.y, g.mass * g.velocity.z, g.angular_velocity.x,
                  g.angular_velocity.y, g.angular_velocity.z, g.radius, g.mass);
    out += line;
  }
  return out;
}

GrainsState read_extended_xyz(const std::string& path) {
  auto refuse = [&](std::size_t line, const std::string& problem) {
    throw SceneError("--state " + path.substr(0, 200) + (line > 0 ? ", line " + std::to_string(line) : "") + ": " +
                     problem);
  };
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) refuse(0, "not a regular file");
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) refuse(1, "empty");
  std::size_t count = 0;
  {
    std::istringstream first(line);
    std::string rest;
    if (!(first >> count) || (first >> rest) || count > max_grains)
      refuse(1, "must be the grain count, at most 10000000");
  }
  if (!std::getline(in, line)) refuse(2, "no comment line");
  std::string value;
  if (!comment_value(line, "Properties", value) || (value != properties && value != world_frame_properties))
    refuse(2, std::string("must name Properties=") + properties + " (pdem's state files)");
  const bool world_frame = value == world_frame_properties;
  GrainsState s;
  s.source = path;
  const std::size_t columns = world_frame ? 11 : 14;
  // A number of the comment line: required, or optional (then `found` says whether it was there).
  auto key_number = [&](const char* key, double& v, bool* found) {
    if (!comment_value(line, key, value)) {
      if (found == nullptr) refuse(2, std::string("has no ") + key + "=");
      return;
    }
    if (!finite_number(value, v))
      refuse(2, std::string(key) + " must be a finite decimal number (got '" + value.substr(0, 64) + "')");
    if (found != nullptr) *found = true;
  };
  key_number("pdem_floor", s.floor, nullptr);
  bool present = false;
  key_number("Time", s.time, &present);
  key_number("pdem_floor_velocity", s.floor_velocity, &present);
  bool driven = false, phased = false;
  double frequency = 0.0;
  key_number("pdem_frequency", frequency, &driven);
  key_number("pdem_drive_phase", s.drive_phase, &phased);
  if (driven != phased) refuse(2, "pdem_frequency and pdem_drive_phase go together (a driven state has both)");
  if (driven && !(frequency > 0.0 && frequency <= 10000.0))
    refuse(2, "pdem_frequency must be in (0, 10000] Hz (got " + number(frequency) + ")");
  if (driven) s.frequency = frequency;
  // Room for what the file can hold (a grain's line is at least 24 bytes), not what its first line claims.
  s.grains.reserve(std::min<std::uintmax_t>(count, std::filesystem::file_size(path, error) / 24));
  for (std::size_t k = 0; k < count; ++k) {
    if (!std::getline(in, line)) refuse(k + 3, "the file ends before grain " + std::to_string(k));
    std::istringstream fields(line);
    std::string species;
    double v[14];
    fields >> species;
    for (std::size_t c = 0; c < columns; ++c) fields >> v[c];
    std::string rest;
    if (!fields || (fields >> rest)) refuse(k + 3, "must be a species and " + std::to_string(columns) + " numbers");
    for (std::size_t c = 0; c < columns; ++c)
      if (!std::isfinite(v[c])) refuse(k + 3, "a number is not finite");
    // The momenta (ASE's) are the velocities times the masses; pdem reads the velocities.
    const double* spin = world_frame ? v + 6 : v + 9;
    const double radius = spin[3], mass = spin[4];
    if (!(radius > 0.0) || !(mass > 0.0)) refuse(k + 3, "radius and mass must be > 0");
    ParticleState g;
    g.position = {v[0], v[1], world_frame ? v[2] : v[2] + s.floor};
    g.velocity = {v[3], v[4], v[5]};
    g.angular_velocity = {spin[0], spin[1], spin[2]};
    g.radius = radius;
    g.mass = mass;
    s.grains.push_back(g);
  }
  if (std::getline(in, line) && line.find_first_not_of(" \t\r") != std::string::npos)
    refuse(count + 3, "more lines than the grain count");
  return s;
}

}  // namespace pdem::damper
