// SPDX-License-Identifier: MIT
#pragma once
// The contact law of docs/physics.md, The contact law, as stateless functions: every force
// path (scalar reference, vectorised kernels, grain-grain and grain-wall)
// evaluates these same expressions. Memoryless: the force depends on the
// current overlap, normal and contact-point velocity only.

#include <cmath>

#include "pdem/vec3.hpp"

namespace pdem {

// Where the tangential force acts, which sets the torque arm (and, for
// consistency of the energy balance, the arm in the contact-point velocity).
enum class TorqueArm {
  radius,         // docs/physics.md, The contact law literally: arm R_i (the paper's law; the default)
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
  bool onset_correction = true;  // the impulse where a contact starts (onset_impulse, below)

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
  Real approach_speed;           // da/dt = -v_n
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
// v_c of i relative to the other body (docs/physics.md, The contact law). The flags let a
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
  response.approach_speed = -normal_velocity;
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

// Where a contact starts, within the step. The kick applies the trapezoid
// of the force over each step, which is second order only where the force
// is smooth: at a contact's start the collisional force gamma_n sqrt(a) da/dt
// switches on as sqrt(s), s the time since the start, and the restitution's
// error falls only as dt^{3/2} (perf/contact_onset_model.py). A contact
// younger than onset_steps steps gets, with the kick, the difference between
// the integral of its onset over the step and the trapezoid of the same
// onset. Its age is estimated from the state alone, without contact history:
// tau = a / (da/dt), since a grows linearly at first. With
// q = max(1 - dt/tau, 0) (the start of the step, as a fraction of tau),
//   J_el = F_el [ (2/5) tau (1 - q^{5/2}) - dt/2 (1 + q^{3/2}) ]   (F_el ~ s^{3/2}),
//   J_c  = F_c  [ (2/3) tau (1 - q^{3/2}) - dt/2 (1 + q^{1/2}) ]   (F_c ~ s^{1/2}),
// along n, with F_c = F_n - F_el; and the tangential force its share: mu
// times the normal impulse where it slides (Coulomb's relation then holds
// for the impulses too), F_t's own sqrt(a) onset, J_t = F_t J_c / F_c, where
// it does not. Two steps measured better than one and than three
// (perf/results/contact-onset-*.md). Only where there is a collisional
// force: a purely elastic contact's onset is second order already, and its
// errors at the start and the end cancel.
inline constexpr double onset_steps = 2.0;

template <class Real>
struct OnsetImpulse {
  Real normal;               // J_el + J_c, along n, N s
  Real collisional;          // J_c: booked in the collisional account
  Real tangential_fraction;  // J_t = tangential_fraction F_t
};

// The lanes in `touching` whose contact is younger than onset_steps steps
// of dt: a < onset_steps (da/dt) dt, which with a > 0 needs da/dt > 0.
template <class Real, class Mask>
inline Mask young_contacts(const Mask& touching, const ContactResponse<Real>& c, const Real& overlap, double dt) {
  return touching & (overlap < Real(onset_steps * dt) * c.approach_speed);
}

// The impulses of the `young` lanes (young_contacts); zero elsewhere.
template <class Real, class Mask>
inline OnsetImpulse<Real> onset_impulse(const ContactParameters& law, const Mask& young, const ContactResponse<Real>& c,
                                        const Real& overlap, double dt) {
  const Real zero(0.0), one(1.0), speed = c.approach_speed;
  // tau = a^2 / (a u), dt / tau = dt u^2 / (a u): one division.
  const Real inverse = one / select(young, overlap * speed, one);
  const Real tau = overlap * overlap * inverse;
  const Real q = fmax(one - Real(dt) * speed * speed * inverse, zero);
  const Real root_q = sqrt(q), q_3_2 = q * root_q, q_5_2 = q * q_3_2;
  const Real half_dt(0.5 * dt);
  const Real elastic_factor = Real(0.4) * tau * (one - q_5_2) - half_dt * (one + q_3_2);
  const Real collisional_factor = Real(2.0 / 3.0) * tau * (one - q_3_2) - half_dt * (one + root_q);
  const Real collisional = collisional_factor * (c.normal_force - c.elastic_force);
  const Real normal = elastic_factor * c.elastic_force + collisional;
  // Approaching, F_n > F_el > 0 in a young lane. Sliding where the cap
  // binds, |F_t| = mu F_n (to round-off: compared with a margin).
  const Real sliding_fraction = normal / select(young, c.normal_force, one);
  const Real coulomb = Real(law.mu) * c.normal_force;
  const auto sliding = dot(c.tangential_force, c.tangential_force) > Real(1.0 - 1e-9) * coulomb * coulomb;
  const Real tangential_fraction = select(sliding, sliding_fraction, collisional_factor);
  return {select(young, normal, zero), select(young, collisional, zero), select(young, tangential_fraction, zero)};
}

}  // namespace pdem
