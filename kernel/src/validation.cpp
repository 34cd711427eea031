#include "validation.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "pdem/error.hpp"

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
  s << name << " must be finite and in " << format_range(low, high, low_open, high_open) << " (got " << value << ")";
  throw Error(ErrorKind::invalid_argument, s.str());
}

void validate_config(const SystemConfig& c) {
  require_in_range("box.length_x", c.box.length_x, 0.0, infinity, true);
  require_in_range("box.length_y", c.box.length_y, 0.0, infinity, true);
  require_in_range("box.height", c.box.height, 0.0, infinity, true);
  require_in_range("contact.kn", c.contact.kn, 0.0, infinity, true);
  require_in_range("contact.gamma_n", c.contact.gamma_n, 0.0, infinity);
  require_in_range("contact.gamma_t", c.contact.gamma_t, 0.0, infinity);
  require_in_range("contact.mu", c.contact.mu, 0.0, infinity);
  require_in_range("gravity", c.gravity, -infinity, infinity);
  require_in_range("skin_fraction", c.skin_fraction, 0.0, 1.0, true);
  require_in_range("max_overlap_fraction", c.max_overlap_fraction, 0.0, 1.0, true);
  require_in_range("max_impact_speed", c.max_impact_speed, 0.0, infinity, true);
  require_in_range("threads", c.threads, 1, 256);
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

void validate_particle(const ParticleState& p, const SystemConfig& c, double floor_z) {
  require_in_range("particle radius", p.radius, 0.0, infinity, true);
  require_in_range("particle mass", p.mass, 0.0, infinity, true);
  require_in_range("particle inertia", p.inertia, 0.0, infinity);
  require_finite_vector("particle position", p.position);
  require_finite_vector("particle velocity", p.velocity);
  require_finite_vector("particle angular_velocity", p.angular_velocity);
  require_in_range("particle position.x", p.position.x, 0.0, c.box.length_x);
  require_in_range("particle position.y", p.position.y, 0.0, c.box.length_y);
  require_in_range("particle position.z (the box spans floor to floor + height)", p.position.z, floor_z,
                   floor_z + c.box.height);
}

}  // namespace pdem
