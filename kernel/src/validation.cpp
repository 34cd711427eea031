// SPDX-License-Identifier: MIT
#include "validation.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "pdem/error.hpp"
#include "pdem/threads.hpp"

namespace pdem {
namespace {

std::string format_range(double low, double high, bool low_open, bool high_open) {
  std::ostringstream s;
  s.precision(6);
  s << (low_open ? "(" : "[");
  if (std::isinf(low)) s << "-inf"; else s << low;
  s << ", ";
  if (std::isinf(high)) s << "inf"; else s << high;
  s << (high_open || std::isinf(high) ? ")" : "]");
  return s.str();
}

constexpr double infinity = std::numeric_limits<double>::infinity();

void require_finite_vector(const std::string& name, const Vec3<double>& v) {
  require_in_range(name + ".x", v.x, -infinity, infinity);
  require_in_range(name + ".y", v.y, -infinity, infinity);
  require_in_range(name + ".z", v.z, -infinity, infinity);
}

}  // namespace

void require_in_range(std::string_view name, double value, double low, double high, bool low_open,
                      bool high_open) {
  const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low) &&
                  (high_open ? value < high : value <= high);
  if (ok) return;
  std::ostringstream s;
  s.precision(10);
  if (std::isinf(low) && std::isinf(high))
    s << name << " must be a finite number (got " << value << ")";
  else
    s << name << " must be finite and in " << format_range(low, high, low_open, high_open) << " (got " << value << ")";
  throw Error(ErrorKind::invalid_argument, s.str());
}

void validate_config(const SystemConfig& c) {
  require_in_range("contact.kn", c.contact.kn, 0.0, infinity, true);
  require_in_range("contact.gamma_n", c.contact.gamma_n, 0.0, infinity);
  require_in_range("contact.gamma_t", c.contact.gamma_t, 0.0, infinity);
  require_in_range("contact.mu", c.contact.mu, 0.0, infinity);
  require_in_range("gravity", c.gravity, -infinity, infinity);
  require_in_range("skin_fraction", c.skin_fraction, 0.0, 1.0, true);
  require_in_range("max_overlap_fraction", c.max_overlap_fraction, 0.0, 1.0, true);
  require_in_range("max_impact_speed", c.max_impact_speed, 0.0, infinity, true);
  require_in_range("threads", c.threads, 0, max_kernel_threads);
  // Enumerations a host may have cast from any integer.
  if (c.contact.torque_arm != TorqueArm::radius && c.contact.torque_arm != TorqueArm::contact_point)
    throw Error(ErrorKind::invalid_argument, "contact.torque_arm must be TorqueArm::radius or TorqueArm::contact_point (got " +
                                                 std::to_string(static_cast<int>(c.contact.torque_arm)) + ")");
  const InstructionSet set = c.instruction_set;
  if (set != InstructionSet::automatic && set != InstructionSet::scalar && set != InstructionSet::avx2 &&
      set != InstructionSet::avx512)
    throw Error(ErrorKind::invalid_argument, "instruction_set must be automatic, scalar, avx2 or avx512 (got " +
                                                 std::to_string(static_cast<int>(set)) + ")");
}

void validate_boundaries(const SystemConfig& c) {
  if (c.walls.size() > static_cast<std::size_t>(max_walls))
    throw Error(ErrorKind::invalid_argument, "walls: at most " + std::to_string(max_walls) + " (got " +
                                                 std::to_string(c.walls.size()) + ")");
  const char* axis_name[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const std::string name = std::string("periodic[") + axis_name[k] + "]";
    require_in_range(name + ".length", c.periodic[k].length, 0.0, infinity);
    require_in_range(name + ".low", c.periodic[k].low, -infinity, infinity);
  }
  if (c.periodic[2].periodic() && c.gravity != 0.0)
    throw Error(ErrorKind::invalid_argument,
                "periodic along z needs gravity = 0: gravity acts along -z, and a grain wrapped across the period "
                "would jump in potential energy (got gravity = " + std::to_string(c.gravity) + " m/s^2)");
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const WallPlane& wall = c.walls[w];
    const std::string name = "wall " + std::to_string(w);
    require_finite_vector(name + " normal", wall.normal);
    require_finite_vector(name + " point", wall.point);
    require_finite_vector(name + " velocity", wall.velocity);
    const double length = std::sqrt(dot(wall.normal, wall.normal));
    if (!(length > 0.0) || !std::isfinite(length))
      throw Error(ErrorKind::invalid_argument, name + " normal must be a non-zero vector of finite length");
    const double components[3] = {wall.normal.x, wall.normal.y, wall.normal.z};
    for (int k = 0; k < 3; ++k) {
      // Parallel to a periodic axis to round-off: a tilted wall would cut the images at another place each period.
      if (c.periodic[k].periodic() && std::fabs(components[k]) > 1e-12 * length) {
        std::ostringstream s;
        s.precision(6);
        s << name << " must be parallel to the periodic axis " << axis_name[k] << ": its normal's " << axis_name[k]
          << " component must be 0 (got " << components[k] / length << " of the unit normal)";
        throw Error(ErrorKind::invalid_argument, s.str());
      }
    }
  }
}

std::string wall_text(const SystemConfig& config, std::size_t w) {
  const WallPlane& wall = config.walls[w];
  std::ostringstream s;
  s.precision(6);
  s << "wall " << w << " (" << (wall.name.empty() ? "" : wall.name + "; ") << "inward normal (" << wall.normal.x
    << ", " << wall.normal.y << ", " << wall.normal.z << "))";
  return s.str();
}

void validate_frame(std::string_view name, const WallFrame& frame) {
  // Every step calls this: the names are built only for a refusal.
  const Vec3<double>& d = frame.displacement;
  const Vec3<double>& v = frame.velocity;
  if (std::isfinite(d.x + d.y + d.z + v.x + v.y + v.z)) return;
  require_finite_vector(std::string(name) + " displacement", frame.displacement);
  require_finite_vector(std::string(name) + " velocity", frame.velocity);
}

namespace {

// validate_particle's conditions, tested without building a message: the
// whole-array setters check every grain, and a message's strings cost ten
// times the test.
bool particle_acceptable(const ParticleState& p, const SystemConfig& c, const WallNow* walls) {
  const auto finite = [](const Vec3<double>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!(std::isfinite(p.radius) && p.radius > 0.0 && std::isfinite(p.mass) && p.mass > 0.0 &&
        std::isfinite(p.inertia) && p.inertia >= 0.0 && finite(p.position) && finite(p.velocity) &&
        finite(p.angular_velocity)))
    return false;
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const WallNow& wall = walls[w];
    const double distance = wall.normal[0] * p.position.x + wall.normal[1] * p.position.y +
                            wall.normal[2] * p.position.z - wall.offset;
    if (!(distance >= 0.0) || p.radius - distance > c.max_overlap_fraction * p.radius) return false;
  }
  for (int k = 0; k < 3; ++k)
    if (c.periodic[k].periodic() && !(p.radius <= c.periodic[k].length / (6.0 * (1.0 + c.skin_fraction)))) return false;
  return true;
}

}  // namespace

void validate_particle(const ParticleState& p, const SystemConfig& c, const WallNow* walls) {
  if (particle_acceptable(p, c, walls)) return;
  require_in_range("particle radius", p.radius, 0.0, infinity, true);
  require_in_range("particle mass", p.mass, 0.0, infinity, true);
  require_in_range("particle inertia", p.inertia, 0.0, infinity);
  require_finite_vector("particle position", p.position);
  require_finite_vector("particle velocity", p.velocity);
  require_finite_vector("particle angular_velocity", p.angular_velocity);
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const WallNow& wall = walls[w];
    const double distance = wall.normal[0] * p.position.x + wall.normal[1] * p.position.y +
                            wall.normal[2] * p.position.z - wall.offset;
    if (!(distance >= 0.0)) {
      std::ostringstream s;
      s.precision(10);
      s << "particle position (" << p.position.x << ", " << p.position.y << ", " << p.position.z
        << ") m must be in front of every wall: it is " << -distance << " m behind " << wall_text(c, w);
      throw Error(ErrorKind::invalid_argument, s.str());
    }
    // As the overlap guard would at the first step, but naming the placement.
    if (p.radius - distance > c.max_overlap_fraction * p.radius) {
      std::ostringstream s;
      s.precision(6);
      s << "particle of radius " << p.radius << " m at (" << p.position.x << ", " << p.position.y << ", "
        << p.position.z << ") m overlaps " << wall_text(c, w) << " by " << (p.radius - distance) / p.radius
        << " of its radius (limit max_overlap_fraction = " << c.max_overlap_fraction << ")";
      throw Error(ErrorKind::invalid_argument, s.str());
    }
  }
  // A period holds three cells of the list's reach, 2 R (1 + skin_fraction)
  // for the largest grain, so that a cell's neighbours across it are distinct (neighbor_list.cpp).
  const char* axis_name[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (!c.periodic[k].periodic()) continue;
    const double largest = c.periodic[k].length / (6.0 * (1.0 + c.skin_fraction));
    require_in_range(std::string("particle radius (the period along ") + axis_name[k] +
                         " must be at least 6 (1 + skin_fraction) radii)",
                     p.radius, 0.0, largest, true);
  }
}

}  // namespace pdem
