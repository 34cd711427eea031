#pragma once
// The contact law of PHYSICS.md section 2, as stateless functions: every force
// path (scalar reference, vectorised kernels, grain-grain and grain-wall)
// evaluates these same expressions. Memoryless: the force depends on the
// current overlap, normal and contact-point velocity only.

#include <cmath>

#include "pdem/vec3.hpp"

namespace pdem {

// Where the tangential force acts, which sets the torque arm (and, for
// consistency of the energy balance, the arm in the contact-point velocity).
enum class TorqueArm {
  radius,         // PHYSICS.md section 2 literally: arm R_i (the paper's law; the default)
  contact_point,  // arm R_i - a/2 to the mid-overlap plane (R_i - a to a wall): the arms
                  // of a pair add up to the centre distance, so angular momentum is
                  // conserved to round-off
};

struct ContactParameters {
  double kn = 4.02e9;        // Hertz stiffness, N m^-3/2
  double gamma_n = 3660.0;   // normal dissipation, kg m^-1/2 s^-1
  double gamma_t = 10980.0;  // tangential dissipation, kg m^-1/2 s^-1
  double mu = 0.3;           // dynamic friction coefficient
  bool clamp = true;         // F_n = max(F_n, 0): no attraction
  TorqueArm torque_arm = TorqueArm::radius;

  bool has_tangential_force() const { return gamma_t > 0.0 && mu > 0.0; }
  // Fraction of the overlap subtracted from a grain's radius to get its torque arm
  // in a grain-grain contact (a grain-wall contact subtracts twice that).
  double arm_overlap_fraction() const { return torque_arm == TorqueArm::contact_point ? 0.5 : 0.0; }
};

template <class Real>
struct ContactResponse {
  Real normal_force;             // F_n (after the clamp, if on), along n; positive repels
  Vec3<Real> tangential_force;   // F_t on grain i
  Real elastic_force;            // F_el = k_n a^{3/2}; F_n - F_el is the collisional (dissipative) part
  Real elastic_energy;           // (2/5) k_n a^{5/2}
};

inline double select(bool condition, double if_true, double if_false) { return condition ? if_true : if_false; }
inline bool any(bool condition) { return condition; }
using std::fmax;
using std::fabs;
using std::fmin;
using std::sqrt;
// The vector types' counterpart (on AVX-512 an estimate refined by Newton steps).
inline double inverse_sqrt(double x) { return 1.0 / std::sqrt(x); }

// overlap a > 0, unit normal n pointing towards grain i, contact-point velocity
// v_c of i relative to the other body (PHYSICS.md section 2). The flags let a
// specialised kernel drop what a scene does not need (gamma_n = 0: no damping
// term; gamma_t = 0 or mu = 0: no tangential force); with both true the law's
// own parameters decide, which is what the reference kernel uses.
template <class Real, bool NormalDamping = true, bool Tangential = true>
inline ContactResponse<Real> contact_response(const ContactParameters& law, const Real& overlap,
                                              const Vec3<Real>& n, const Vec3<Real>& contact_velocity) {
  const Real root_overlap = sqrt(overlap);
  const Real elastic = Real(law.kn) * overlap * root_overlap;  // F_el = k_n a^{3/2}
  const Real normal_velocity = dot(contact_velocity, n);      // v_n = -da/dt
  Real normal = elastic;
  if constexpr (NormalDamping) {
    normal = elastic - Real(law.gamma_n) * root_overlap * normal_velocity;
    if (law.clamp) normal = fmax(normal, Real(0.0));
  }

  ContactResponse<Real> response;
  response.normal_force = normal;
  response.elastic_force = elastic;
  response.elastic_energy = Real(0.4) * elastic * overlap;
  if constexpr (Tangential) {
    // Viscous tangential force, capped by Coulomb: |F_t| = min(gamma_t sqrt(a) |v_t|, mu |F_n|).
    const Vec3<Real> tangential_velocity = contact_velocity - normal_velocity * n;
    const Real viscous_coefficient = Real(law.gamma_t) * root_overlap;
    const Real speed_squared = dot(tangential_velocity, tangential_velocity);
    const Real coulomb = Real(law.mu) * fabs(normal);
    // The cap binds where (gamma_t sqrt(a) |v_t|)^2 > (mu |F_n|)^2, and then |v_t| > 0.
    // Compared squared, so that 1/|v_t| is taken only where (for a vector, in
    // any lane where) the cap binds.
    const auto capped = viscous_coefficient * viscous_coefficient * speed_squared > coulomb * coulomb;
    Real coefficient = viscous_coefficient;
    if (any(capped)) coefficient = select(capped, coulomb * inverse_sqrt(select(capped, speed_squared, Real(1.0))),
                                          viscous_coefficient);
    response.tangential_force = -(coefficient * tangential_velocity);
  } else {
    response.tangential_force = {Real(0.0), Real(0.0), Real(0.0)};
  }
  return response;
}

}  // namespace pdem
