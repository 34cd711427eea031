// SPDX-License-Identifier: MIT
#pragma once
// An independent solution of the one-dimensional viscoelastic collision
// m_eff a'' = -k_n a^{3/2} - gamma_n sqrt(a) a' (docs/physics.md, The contact law), by
// classical fourth-order Runge-Kutta with a fine fixed step and the end event
// located by bisection: a method unrelated to the kernel's velocity Verlet.

#include <algorithm>
#include <cmath>

namespace pdem::testing {

struct ReferenceCollision {
  double restitution;  // outgoing / incoming normal speed
  double duration;     // time to the end event
};

inline ReferenceCollision reference_collision(double effective_mass, double kn, double gamma_n, bool clamp,
                                              double impact_speed, int steps_per_contact_time) {
  struct State { double a, rate; };  // overlap and its rate da/dt
  auto force = [&](const State& s) {
    const double a = std::max(s.a, 0.0);
    const double f = kn * a * std::sqrt(a) + gamma_n * std::sqrt(a) * s.rate;
    return clamp ? std::max(f, 0.0) : f;
  };
  auto derivative = [&](const State& s) { return State{s.rate, -force(s) / effective_mass}; };
  auto rk4 = [&](const State& s, double h) {
    const State k1 = derivative(s);
    const State k2 = derivative({s.a + 0.5 * h * k1.a, s.rate + 0.5 * h * k1.rate});
    const State k3 = derivative({s.a + 0.5 * h * k2.a, s.rate + 0.5 * h * k2.rate});
    const State k4 = derivative({s.a + h * k3.a, s.rate + h * k3.rate});
    return State{s.a + h / 6 * (k1.a + 2 * k2.a + 2 * k3.a + k4.a),
                 s.rate + h / 6 * (k1.rate + 2 * k2.rate + 2 * k3.rate + k4.rate)};
  };
  // The collision ends when the overlap returns to zero or, with the clamp,
  // when the total normal force reaches zero on the way out (afterwards no
  // force acts: the bodies separate at constant speed).
  auto ended = [&](const State& s) {
    if (s.rate >= 0.0) return false;
    if (s.a <= 0.0) return true;
    return clamp && kn * s.a * std::sqrt(s.a) + gamma_n * std::sqrt(s.a) * s.rate <= 0.0;
  };
  const double elastic_time = 3.2181 * std::pow(effective_mass / kn, 0.4) * std::pow(impact_speed, -0.2);
  const double h = elastic_time / steps_per_contact_time;
  State s{0.0, impact_speed};
  double t = 0.0;
  while (true) {
    const State next = rk4(s, h);
    if (ended(next)) {
      double low = 0.0, high = h;  // bisection on the length of the last step
      for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (low + high);
        (ended(rk4(s, mid)) ? high : low) = mid;
      }
      const State end = rk4(s, high);
      return {-end.rate / impact_speed, t + high};
    }
    s = next;
    t += h;
  }
}

}  // namespace pdem::testing
