// SPDX-License-Identifier: MIT
#pragma once
// The zero-restitution single-particle model (docs/paper.md, The reference models, after
// Friend and Kinra 2000): the enclosure (M on K and C, base A cos(w t)) with
// one point mass m_p = N m free to move in z within a clearance G between
// floor and ceiling. Impacts are perfectly plastic (momentum conserved,
// relative velocity zero); the mass then rides the floor (or the ceiling)
// while the contact force stays compressive and separates when it would turn
// tensile. Between events the motion is a linear oscillator under harmonic
// forcing, propagated in closed form (linear_oscillator.hpp); every event is
// located to 1e-13 s without missing any (event_search.hpp). The energy
// integrals (base work, dashpot) are Gauss-Legendre quadratures of the
// closed-form motion, exact to round-off.

#include <cstdint>
#include <vector>

namespace pdem::damper {

struct ZeroRestitutionDevice {
  double enclosure_mass;  // M, kg
  double spring;          // K, N/m
  double dashpot;         // C, N s/m (> 0)
  double amplitude;       // A, m
  double gravity;         // g, m/s^2
  double particle_mass;   // m_p, kg (>= 0)
  double clearance;       // G, m (>= 0)
};

struct ZeroRestitutionSettings {
  // Cycles run and discarded before measuring; 0: automatic, long against the
  // free decay time 2M/C (30 of them, and at least 100 cycles).
  std::int64_t transient_cycles = 0;
  std::int64_t measured_cycles = 1000;  // the window (a whole number of periods of it is used)
  int longest_period = 64;              // periods up to this many drive cycles are recognised
  bool record_impacts = false;          // keep every impact of the measured window (ZeroRestitutionPoint::impacts)
};

struct ZeroRestitutionImpact {
  double t;                  // s from the start of the run
  bool ceiling;              // at the ceiling (else the floor)
  double gap;                // m: the mass's distance to the wall where the search placed the impact (0 exactly at it)
  double enclosure_velocity;  // m/s, just before
  double mass_velocity;       // m/s, just before
  double common_velocity;     // m/s, after: the two move together
};

struct ZeroRestitutionCycle {  // one measured drive cycle
  double z_min, z_max;         // m
  double base_work, dashpot, impact_loss;  // J, within the cycle
  std::int64_t impacts_floor, impacts_ceiling;
};

struct ZeroRestitutionPoint {
  double f = 0;                 // Hz
  double z_amp = 0;             // m, half of (max z - min z) over the measured window
  double z_amp_cycle_mean = 0;  // m, mean over the measured cycles of each cycle's half range
  double E_imp = 0, E_dashpot = 0, W_base = 0;  // J per cycle
  double stored_change = 0;     // J per cycle: W_base - E_dashpot - E_imp up to round-off
  double energy_residual = 0;   // J over the window: stored change - (W_base - E_dashpot - E_imp)
  double impacts_floor = 0, impacts_ceiling = 0;  // per cycle
  int period = 0;               // drive cycles per period of the response; 0: aperiodic within the window
  std::int64_t cycles = 0;      // measured cycles (a whole number of periods)
  std::int64_t transient_cycles = 0;
  // The state at the window's end, the start of a drive cycle (the base at
  // +A): the enclosure's height and velocity, the mass's height above the
  // floor and its velocity (m, m/s).
  double end_z = 0, end_v = 0, end_gap = 0, end_u = 0;
  std::vector<ZeroRestitutionCycle> per_cycle;  // the measured cycles
  std::vector<ZeroRestitutionImpact> impacts;   // with settings.record_impacts: the measured window's
};

// The stationary response at drive frequency f (Hz). The run starts from the
// linear steady state of M + m_p with the mass resting on the floor. Throws
// pdem::Error (invalid_argument) for parameters outside the model's range.
ZeroRestitutionPoint solve_zero_restitution(const ZeroRestitutionDevice& device, double f,
                                            const ZeroRestitutionSettings& settings = {});

}  // namespace pdem::damper
