// SPDX-License-Identifier: MIT
// The resonance search on responses whose peak is known: the analytic
// base-excited oscillator (exact points), the same with scatter added, and a
// peak beyond the initial range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "resonance.hpp"
#include "sdof.hpp"

namespace {

using pdem::damper::ResonanceResult;
using pdem::damper::ResonanceSample;
using pdem::damper::ResonanceSettings;

// The peak of the transmissibility sqrt((K^2 + (Cw)^2) / ((K - M w^2)^2 + (Cw)^2)):
// (w / w_n)^2 = (sqrt(1 + 8 zeta^2) - 1) / (4 zeta^2).
double analytic_peak(double mass, double spring, double dashpot) {
  const double zeta = dashpot / (2.0 * std::sqrt(spring * mass));
  const double ratio_squared = (std::sqrt(1.0 + 8.0 * zeta * zeta) - 1.0) / (4.0 * zeta * zeta);
  return std::sqrt(ratio_squared * spring / mass) / (2.0 * std::numbers::pi);
}

pdem::damper::ResponseEvaluator oscillator(double mass, double spring, double dashpot, double noise, int* calls,
                                           unsigned seed = 7) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [=](const std::vector<double>& f) {
    std::normal_distribution<double> gauss(0.0, noise);
    std::vector<ResonanceSample> out;
    for (const double x : f) {
      const double z = 0.0045 * pdem::damper::sdof_amplitude_ratio(mass, spring, dashpot, x);
      out.push_back({x, z + (noise > 0 ? gauss(*rng) : 0.0), noise});
    }
    *calls += static_cast<int>(f.size());
    return out;
  };
}

TEST(ResonanceSearch, FindsTheAnalyticOscillatorsPeakToAThousandthOfAHertz) {
  // The paper's empty enclosure (15.16 Hz, damping ratio 0.0168) and the
  // M + m_p one (14.48 Hz), and a heavily damped one with a broad peak.
  struct Case { double mass, spring, dashpot; };
  for (const Case c : {Case{2.37, 21500.0, 7.6}, Case{2.597, 21500.0, 7.6}, Case{2.37, 21500.0, 150.0}}) {
    int calls = 0;
    ResonanceSettings settings;
    settings.f_low = 10.0, settings.f_high = 20.0, settings.tolerance = 0.02;
    const ResonanceResult r = pdem::damper::find_resonance(oscillator(c.mass, c.spring, c.dashpot, 0.0, &calls), settings);
    const double exact = analytic_peak(c.mass, c.spring, c.dashpot);
    EXPECT_NEAR(r.f_r, exact, 1e-3) << "dashpot " << c.dashpot;
    EXPECT_TRUE(r.resolved);
    EXPECT_FALSE(r.noise_limited);
    EXPECT_LE(r.f_r_uncertainty, 0.02);
    const double z_peak = 0.0045 * pdem::damper::sdof_amplitude_ratio(c.mass, c.spring, c.dashpot, exact);
    EXPECT_NEAR(r.z_r / z_peak, 1.0, 1e-5);
    // Bracketing and halving: 9 grid points and about 2 log2(1.25 Hz / 0.02 Hz) more.
    EXPECT_LE(calls, 9 + 16);
    EXPECT_EQ(static_cast<int>(r.points.size()), calls);
  }
}

TEST(ResonanceSearch, WidensTheRangeWhenThePeakLiesBeyondIt) {
  int calls = 0;
  ResonanceSettings settings;
  settings.f_low = 16.0, settings.f_high = 20.0;
  const ResonanceResult r = pdem::damper::find_resonance(oscillator(2.37, 21500.0, 7.6, 0.0, &calls), settings);
  EXPECT_NEAR(r.f_r, analytic_peak(2.37, 21500.0, 7.6), 1e-3);
  EXPECT_TRUE(r.resolved);
}

TEST(ResonanceSearch, StopsOnTheScatterAndStatesAnUncertaintyThatHoldsThePeak) {
  // A broad peak (C = 150 N s/m: z_r = 7.6 mm) with 1 % scatter per point:
  // the search stops where the bracket's points agree within their scatter,
  // and the true peak lies within the stated uncertainty (three times it,
  // for a 3-sigma statement over seeds).
  int calls = 0;
  ResonanceSettings settings;
  settings.f_low = 10.0, settings.f_high = 20.0;
  const double exact = analytic_peak(2.37, 21500.0, 150.0);
  const double z_peak = 0.0045 * pdem::damper::sdof_amplitude_ratio(2.37, 21500.0, 150.0, exact);
  const ResonanceResult r =
      pdem::damper::find_resonance(oscillator(2.37, 21500.0, 150.0, 0.01 * z_peak, &calls), settings);
  EXPECT_TRUE(r.noise_limited);
  EXPECT_GT(r.f_r_uncertainty, 0.02);
  EXPECT_LT(std::fabs(r.f_r - exact), 3.0 * r.f_r_uncertainty);
  EXPECT_NEAR(r.z_r / z_peak, 1.0, 0.04);
  EXPECT_LT(calls, 40);
}

TEST(ResonanceSearch, ResolvesABroadPeakFromPointsWithMeasuredErrorBars) {
  // Peaks as broad as the optimum's (damping ratio 0.07: z_r / A = 7, as
  // 32 mm against 4.5 mm) and broader (0.33), with points whose errors are
  // 0.1 % (the optimum's are 0.05 to 0.2 %): bisection stops on the
  // scatter, and a weighted parabola through the points near the top,
  // refined by pairs of points at its vertex, gives f_r to the tolerance.
  // Over 40 seeds the stated uncertainty (one standard error) holds the
  // exact peak within two of it in most of them.
  struct Case {
    double mass, dashpot, tolerance;
  };
  for (const Case c : {Case{2.6, 33.0, 0.02}, Case{2.37, 150.0, 0.05}}) {
    const double exact = analytic_peak(c.mass, 21500.0, c.dashpot);
    const double z_peak = 0.0045 * pdem::damper::sdof_amplitude_ratio(c.mass, 21500.0, c.dashpot, exact);
    int resolved = 0, covered = 0;
    const int seeds = 40;
    for (int seed = 1; seed <= seeds; ++seed) {
      int calls = 0;
      ResonanceSettings settings;
      settings.f_low = 10.0, settings.f_high = 20.0, settings.tolerance = c.tolerance;
      const ResonanceResult r = pdem::damper::find_resonance(
          oscillator(c.mass, 21500.0, c.dashpot, 0.001 * z_peak, &calls, static_cast<unsigned>(seed)), settings);
      resolved += r.resolved;
      covered += std::fabs(r.f_r - exact) <= 2.0 * r.f_r_uncertainty;
      EXPECT_LE(calls, 9 + 16 + 2 * settings.refinement_rounds + 1);
    }
    std::printf("C = %g N s/m, 0.1 %% errors: %d of %d resolved to %g Hz, %d within two standard errors\n", c.dashpot,
                resolved, seeds, c.tolerance, covered);
    EXPECT_GE(resolved, seeds * 9 / 10) << "C = " << c.dashpot;
    EXPECT_GE(covered, seeds * 8 / 10) << "C = " << c.dashpot;
  }
}

TEST(ResonanceSearch, PreciseFlanksDoNotPinAnIrregularPeaksVertex) {
  // The tall box's peak: its flanks are regular and known to 0.05 %, its
  // top irregular, known to 5 % a point (a narrow bump of 16 mm on 56 mm).
  // Precise flank points at equal heights pin a parabola's axis however
  // far the top's points scatter, so the fit's own error alone comes out
  // far too small; the stated uncertainty must still hold the true peak.
  const double peak = 15.27;
  int covered = 0;
  const int seeds = 40;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto rng = std::make_shared<std::mt19937_64>(static_cast<unsigned>(seed));
    auto bump = [=](const std::vector<double>& f) {
      std::vector<ResonanceSample> out;
      for (const double x : f) {
        const double z = 0.056 + 0.016 * std::exp(-std::pow((x - peak) / 0.15, 2));
        const double error = z > 0.060 ? 0.05 * z : 5e-4 * z;
        out.push_back({x, z + std::normal_distribution<double>(0.0, error)(*rng), error});
      }
      return out;
    };
    ResonanceSettings settings;
    settings.f_low = 13.5, settings.f_high = 16.5, settings.grid_points = 5, settings.tolerance = 0.05;
    const ResonanceResult r = pdem::damper::find_resonance(bump, settings);
    covered += std::fabs(r.f_r - peak) <= 2.0 * r.f_r_uncertainty;
  }
  std::printf("an irregular top between precise flanks: the peak within two stated uncertainties in %d of %d\n",
              covered, seeds);
  EXPECT_GE(covered, seeds * 8 / 10);
}

}  // namespace
