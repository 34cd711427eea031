// SPDX-License-Identifier: MIT
#pragma once
// The base-excited linear oscillator of docs/physics.md (The device) and docs/paper.md (The reference models),
//   m z'' = -K (z - z_b) - C (z' - z_b') - m g,   z_b = A cos(w t),
// propagated exactly: z = static sag + steady harmonic response + the free
// (homogeneous) motion left by the initial state. The zero-restitution model
// uses it for the enclosure alone (m = M) and for enclosure and mass together
// (m = M + m_p); every phase between two events is one such motion.

#include <array>
#include <cmath>
#include <complex>

namespace pdem::damper {

struct OscillatorParameters {
  double mass;       // kg
  double spring;     // K, N/m
  double dashpot;    // C, N s/m (>= 0)
  double amplitude;  // A, m
  double omega;      // w, rad/s
  double gravity;    // g, m/s^2 along -z
};

// The steady harmonic response Z (complex amplitude of z - z_static) of the
// oscillator, Z = A (K + i C w) / (K - m w^2 + i C w).
inline std::complex<double> steady_response(const OscillatorParameters& p) {
  const std::complex<double> numerator(p.spring, p.dashpot * p.omega);
  const std::complex<double> denominator(p.spring - p.mass * p.omega * p.omega, p.dashpot * p.omega);
  return p.amplitude * numerator / denominator;
}

// z and its first four time derivatives.
using Derivatives = std::array<double, 5>;

class LinearOscillator {
 public:
  // The motion from state (z0, v0) at absolute time t0.
  LinearOscillator(const OscillatorParameters& p, double t0, double z0, double v0)
      : p_(p), response_(steady_response(p)), drive_phase_(std::polar(1.0, p.omega * t0)) {
    decay_ = 0.5 * p.dashpot / p.mass;
    natural_squared_ = p.spring / p.mass;
    detuning_ = natural_squared_ - decay_ * decay_;
    const Derivatives steady = steady_at(0.0);
    h0_ = z0 - steady[0];
    h1_ = v0 - steady[1];
    // The free motion's energy 1/2 K h^2 + 1/2 m h'^2 never grows (the
    // dashpot only takes energy out), which bounds |h| and |h'| for all later
    // times; the ODE then bounds the higher derivatives.
    const double energy = 0.5 * p.spring * h0_ * h0_ + 0.5 * p.mass * h1_ * h1_;
    free_bound_[0] = std::sqrt(2.0 * energy / p.spring);
    free_bound_[1] = std::sqrt(2.0 * energy / p.mass);
    for (int k = 2; k < 6; ++k)
      free_bound_[k] = natural_squared_ * free_bound_[k - 2] + 2.0 * decay_ * free_bound_[k - 1];
  }

  // z^(k)(t0 + tau), k = 0..4.
  Derivatives at(double tau) const {
    Derivatives z = steady_at(tau);
    const Derivatives h = free_at(tau);
    for (int k = 0; k < 5; ++k) z[k] += h[k];
    return z;
  }

  // The base z_b^(k)(t0 + tau), k = 0..4.
  Derivatives base_at(double tau) const { return harmonic(p_.amplitude, tau); }

  // Bounds, valid for every tau >= 0, on |d^k/dt^k (z - c z_b)| for k = 0..5
  // (c = 0: z itself; c = 1: the spring's stretch).
  double derivative_bound(int k, double c) const {
    return std::pow(p_.omega, k) * std::abs(response_ - c * p_.amplitude) + free_bound_[k] +
           (k == 0 ? std::fabs(static_sag()) : 0.0);
  }

  const OscillatorParameters& parameters() const { return p_; }

 private:
  double static_sag() const { return -p_.mass * p_.gravity / p_.spring; }

  // Re[(i w)^k X e^{i w (t0 + tau)}] for k = 0..4.
  Derivatives harmonic(std::complex<double> x, double tau) const {
    std::complex<double> term = x * drive_phase_ * std::polar(1.0, p_.omega * tau);
    const std::complex<double> i_omega(0.0, p_.omega);
    Derivatives d{};
    for (int k = 0; k < 5; ++k, term *= i_omega) d[k] = term.real();
    return d;
  }

  Derivatives steady_at(double tau) const {
    Derivatives d = harmonic(response_, tau);
    d[0] += static_sag();
    return d;
  }

  // h'' + 2 a h' + w0^2 h = 0 from h(0) = h0, h'(0) = h1:
  //   h  = e^{-a tau} [h0 c + (h1 + a h0) s],  h' = e^{-a tau} [h1 c - (a h1 + w0^2 h0) s]
  // with c' = -(w0^2 - a^2) s and s' = c: cos and sin/w_d when under-damped,
  // cosh and sinh/q when over-damped, their series near critical damping.
  Derivatives free_at(double tau) const {
    double c, s, envelope = std::exp(-decay_ * tau);
    const double x = detuning_ * tau * tau;
    if (std::fabs(x) < 1e-6) {
      c = 1.0 - x / 2.0 + x * x / 24.0;
      s = tau * (1.0 - x / 6.0 + x * x / 120.0);
    } else if (detuning_ > 0.0) {
      const double w = std::sqrt(detuning_);
      c = std::cos(w * tau);
      s = std::sin(w * tau) / w;
    } else {
      // e^{-a tau} cosh(q tau) and e^{-a tau} sinh(q tau) / q from the two
      // real exponentials, which do not overflow for large damping.
      const double q = std::sqrt(-detuning_);
      const double slow = std::exp((q - decay_) * tau), fast = std::exp(-(q + decay_) * tau);
      c = 0.5 * (slow + fast);
      s = 0.5 * (slow - fast) / q;
      envelope = 1.0;
    }
    Derivatives h{};
    h[0] = envelope * (h0_ * c + (h1_ + decay_ * h0_) * s);
    h[1] = envelope * (h1_ * c - (decay_ * h1_ + natural_squared_ * h0_) * s);
    for (int k = 2; k < 5; ++k) h[k] = -natural_squared_ * h[k - 2] - 2.0 * decay_ * h[k - 1];
    return h;
  }

  OscillatorParameters p_;
  std::complex<double> response_;
  std::complex<double> drive_phase_;  // e^{i w t0}
  double decay_ = 0, natural_squared_ = 0, detuning_ = 0;
  double h0_ = 0, h1_ = 0;
  std::array<double, 6> free_bound_{};
};

}  // namespace pdem::damper
