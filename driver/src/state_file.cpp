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

constexpr const char* properties = "species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1:mass:R:1";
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
         "\" Origin=\"0 0 " + number(s.floor) + "\" Properties=" + properties + " Time=" + number(s.time) +
         " pdem_floor=" + number(s.floor) + " pbc=\"F F F\"\n";
  for (const ParticleState& g : s.grains) {
    char line[512];
    std::snprintf(line, sizeof line, "X %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  g.position.x, g.position.y, g.position.z, g.velocity.x, g.velocity.y, g.velocity.z,
                  g.angular_velocity.x, g.angular_velocity.y, g.angular_velocity.z, g.radius, g.mass);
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
  if (!comment_value(line, "Properties", value) || value != properties)
    refuse(2, std::string("must name Properties=") + properties + " (pdem's state files)");
  GrainsState s;
  if (!comment_value(line, "pdem_floor", value)) refuse(2, "has no pdem_floor=");
  if (!finite_number(value, s.floor)) refuse(2, "pdem_floor must be a finite decimal number (got '" + value.substr(0, 64) + "')");
  if (comment_value(line, "Time", value) && !finite_number(value, s.time))
    refuse(2, "Time must be a finite decimal number (got '" + value.substr(0, 64) + "')");
  // Room for what the file can hold (a grain's line is at least 24 bytes), not what its first line claims.
  s.grains.reserve(std::min<std::uintmax_t>(count, std::filesystem::file_size(path, error) / 24));
  for (std::size_t k = 0; k < count; ++k) {
    if (!std::getline(in, line)) refuse(k + 3, "the file ends before grain " + std::to_string(k));
    std::istringstream fields(line);
    std::string species;
    double v[11];
    fields >> species;
    for (double& x : v) fields >> x;
    std::string rest;
    if (!fields || (fields >> rest)) refuse(k + 3, "must be a species and 11 numbers");
    for (const double x : v)
      if (!std::isfinite(x)) refuse(k + 3, "a number is not finite");
    if (!(v[9] > 0.0) || !(v[10] > 0.0)) refuse(k + 3, "radius and mass must be > 0");
    ParticleState g;
    g.position = {v[0], v[1], v[2]};
    g.velocity = {v[3], v[4], v[5]};
    g.angular_velocity = {v[6], v[7], v[8]};
    g.radius = v[9];
    g.mass = v[10];
    s.grains.push_back(g);
  }
  if (std::getline(in, line) && line.find_first_not_of(" \t\r") != std::string::npos)
    refuse(count + 3, "more lines than the grain count");
  return s;
}

}  // namespace pdem::damper
