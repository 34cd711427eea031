// SPDX-License-Identifier: MIT
// The zero-restitution single-particle model (docs/paper.md, The reference models) against
// closed forms: without separation it is the M + m_p oscillator; its energy
// balance closes over the window; impacts conserve momentum; and the
// measured responses are periodic where they should be.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "linear_oscillator.hpp"
#include "pdem/error.hpp"
#include "sdof.hpp"
#include "zero_restitution.hpp"

namespace {

using pdem::damper::ZeroRestitutionDevice;
using pdem::damper::ZeroRestitutionPoint;
using pdem::damper::solve_zero_restitution;

// The paper's device (docs/physics.md, The device) with N = 250 grains as one mass,
// and the clearance of the paper's optimum box above a 35 mm bed.
ZeroRestitutionDevice paper_device(double clearance = 0.12255 - 0.035) {
  return {2.37, 21500.0, 7.6, 0.0045, 9.81, 0.227, clearance};
}

TEST(LinearOscillator, MatchesTheClosedFormAtEveryDampingRegime) {
  // Under-, critically and over-damped free motion from z = 1, z' = 0 (no
  // drive, no gravity) against the textbook solutions.
  const double m = 2.0, k = 50.0;  // w0 = 5
  const double critical = 2.0 * std::sqrt(k * m);
  for (const double ratio : {0.1, 1.0, 3.0}) {
    const pdem::damper::OscillatorParameters p{m, k, ratio * critical, 0.0, 1.0, 0.0};
    const pdem::damper::LinearOscillator motion(p, 0.3, 1.0, 0.0);
    for (const double t : {0.0, 0.1, 0.7, 2.0}) {
      const double a = ratio * 5.0, w0 = 5.0;
      double exact;
      if (ratio < 1.0) {
        const double wd = w0 * std::sqrt(1.0 - ratio * ratio);
        exact = std::exp(-a * t) * (std::cos(wd * t) + a / wd * std::sin(wd * t));
      } else if (ratio == 1.0) {
        exact = std::exp(-a * t) * (1.0 + a * t);
      } else {
        const double q = w0 * std::sqrt(ratio * ratio - 1.0);
        exact = std::exp(-a * t) * (std::cosh(q * t) + a / q * std::sinh(q * t));
      }
      EXPECT_NEAR(motion.at(t)[0], exact, 1e-12) << "damping ratio " << ratio << ", t = " << t;
      // The ODE holds for the derivatives it returns.
      const auto z = motion.at(t);
      EXPECT_NEAR(m * z[2] + p.dashpot * z[1] + k * z[0], 0.0, 1e-10);
    }
  }
}

TEST(ZeroRestitutionModel, WithoutSeparationIsTheCombinedOscillator) {
  // Far below resonance the enclosure's acceleration stays under g, so the
  // mass never leaves the floor: the response is that of M + m_p exactly.
  // Also with no clearance at all, at any frequency.
  const ZeroRestitutionDevice device = paper_device();
  for (const double f : {2.0, 4.0}) {
    const ZeroRestitutionPoint r = solve_zero_restitution(device, f);
    const double exact = device.amplitude * pdem::damper::sdof_amplitude_ratio(2.37 + 0.227, 21500.0, 7.6, f);
    EXPECT_NEAR(r.z_amp / exact, 1.0, 1e-12) << f;
    EXPECT_EQ(r.impacts_floor + r.impacts_ceiling, 0.0);
    EXPECT_EQ(r.period, 1);
    EXPECT_NEAR(r.E_imp, 0.0, 0.0);
  }
  ZeroRestitutionDevice locked = paper_device(0.0);
  for (const double f : {10.0, 14.48, 20.0}) {
    const ZeroRestitutionPoint r = solve_zero_restitution(locked, f);
    const double exact = locked.amplitude * pdem::damper::sdof_amplitude_ratio(2.37 + 0.227, 21500.0, 7.6, f);
    EXPECT_NEAR(r.z_amp / exact, 1.0, 1e-12) << f;
    EXPECT_NEAR(r.z_amp_cycle_mean / exact, 1.0, 1e-12) << f;
  }
}

TEST(ZeroRestitutionModel, EnergyBalanceClosesOverTheWindow) {
  // Work put in = dashpot + impacts + stored change, to 1e-9 of the work,
  // in periodic and aperiodic responses alike.
  const ZeroRestitutionDevice device = paper_device();
  for (const double f : {8.0, 12.0, 14.0, 15.0, 16.0, 21.0}) {
    const ZeroRestitutionPoint r = solve_zero_restitution(device, f);
    const double work = r.W_base * static_cast<double>(r.cycles);
    EXPECT_LT(std::fabs(r.energy_residual), 1e-9 * work) << "f = " << f;
    EXPECT_GT(r.W_base, 0.0);
    // Stationary: the stored energy does not drift against the work.
    if (r.period > 0) {
      EXPECT_LT(std::fabs(r.stored_change), 1e-6 * r.W_base) << "f = " << f;
    }
  }
}

TEST(ZeroRestitutionModel, ImpactsConserveMomentumWhereTheGapCloses) {
  // At every impact of the window: the mass is at the wall to within its
  // approach speed times the 1e-13 s resolution of the event search, the
  // mass approaches the wall, and the plastic impact conserves the momentum
  // of enclosure and mass (to round-off). Both walls, at resonance and in
  // an aperiodic band.
  pdem::damper::ZeroRestitutionSettings settings;
  settings.record_impacts = true;
  settings.measured_cycles = 300;
  for (const double f : {14.0, 15.0, 17.0}) {
    const ZeroRestitutionPoint r = solve_zero_restitution(paper_device(), f, settings);
    ASSERT_GT(r.impacts.size(), 100u) << f;
    int ceiling = 0;
    for (const auto& i : r.impacts) {
      const double approach = i.mass_velocity - i.enclosure_velocity;  // > 0 towards the ceiling
      EXPECT_LE(std::fabs(i.gap), std::fabs(approach) * 2e-13 + 1e-15) << "f = " << f << ", t = " << i.t;
      EXPECT_TRUE(i.ceiling ? approach >= 0.0 : approach <= 0.0) << "f = " << f << ", t = " << i.t;
      const double before = 2.37 * i.enclosure_velocity + 0.227 * i.mass_velocity;
      EXPECT_NEAR((2.37 + 0.227) * i.common_velocity, before, 1e-14 * (std::fabs(before) + 1.0));
      ceiling += i.ceiling;
    }
    EXPECT_GT(ceiling, 0) << f;
    // The impacts per cycle reported are those recorded, over the cycles measured.
    const double window_end = static_cast<double>(r.transient_cycles + r.cycles) / f;
    double counted = 0;
    for (const auto& i : r.impacts) counted += i.t < window_end;
    EXPECT_NEAR(counted, (r.impacts_floor + r.impacts_ceiling) * static_cast<double>(r.cycles), 1e-9) << f;
  }
}

}  // namespace
