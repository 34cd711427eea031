// SPDX-License-Identifier: MIT
// The stationarity test's statistics (stationarity.hpp) on synthetic series
// of known answer: correlated noise of known autocorrelation time, an
// exponential approach and a decaying beat of known amplitude, and an
// elastic bed that keeps taking up energy.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "stationarity.hpp"

namespace pdem::damper {
namespace {

// An AR(1) series x_k = mean + phi (x_{k-1} - mean) + noise, started in its
// stationary distribution (spread `spread`): integrated autocorrelation
// time (1 + phi) / (1 - phi).
std::vector<double> ar1(std::size_t n, double mean, double spread, double phi, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> x(n);
  double deviation = spread * gauss(rng);
  const double innovation = spread * std::sqrt(1.0 - phi * phi);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = mean + deviation;
    deviation = phi * deviation + innovation * gauss(rng);
  }
  return x;
}

TEST(Stationarity, AutocorrelationTimeOfALongAr1SeriesIsItsClosedForm) {
  std::mt19937_64 rng(11);
  for (const double phi : {0.0, 0.5, 0.8}) {
    const double exact = (1.0 + phi) / (1.0 - phi);
    const std::vector<double> x = ar1(200000, 1.0, 0.1, phi, rng);
    // The estimate's relative error at n samples is about sqrt(4 tau / n): 1.6 % at tau = 9.
    EXPECT_NEAR(integrated_autocorrelation_time(x), exact, 0.06 * exact) << "phi = " << phi;
  }
}

TEST(Stationarity, TwoStandardErrorsCoverTheTrueMeanOfCorrelatedNoiseIn95PercentOfCases) {
  // Windows shorter than the test measures over (20 cycles) and as long as
  // a point runs, with autocorrelation times of 1 to 5 cycles, as measured at
  // the paper's optimum (about 3) and in the tall box.
  std::mt19937_64 rng(12);
  struct Case {
    std::size_t n;
    double phi;
  };
  for (const Case c : {Case{10, 0.0}, Case{20, 0.0}, Case{20, 0.5}, Case{40, 0.5}, Case{50, 0.67}, Case{200, 0.67},
                       Case{400, 0.5}}) {
    const int trials = 4000;
    int covered = 0;
    for (int t = 0; t < trials; ++t) {
      const MeanEstimate e = estimate_mean(ar1(c.n, 5.0, 0.2, c.phi, rng));
      covered += std::fabs(e.mean - 5.0) <= 2.0 * e.sem;
    }
    const double coverage = static_cast<double>(covered) / trials;
    // 4000 trials give the coverage to 0.35 % (one binomial standard error);
    // the band allows for the estimator's small-sample bias, on the
    // conservative side more than the other.
    EXPECT_GE(coverage, 0.92) << "n = " << c.n << ", phi = " << c.phi;
    EXPECT_LE(coverage, 0.99) << "n = " << c.n << ", phi = " << c.phi;
  }
}

TEST(Stationarity, TheMeanOfAnAlternatingSeriesIsKnownToItsEndEffect) {
  // A bed that repeats every two cycles (the tall box at 14.64 Hz): the
  // per-cycle energy alternates by +-40 %, so the mean of an even window is
  // nearly exact and that of an odd one off by the alternation over n.
  std::mt19937_64 rng(23);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int covered = 0;
  const int trials = 1000;
  for (int t = 0; t < trials; ++t) {
    const std::size_t n = 100 + static_cast<std::size_t>(t % 2);
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = 1.0 + (k % 2 == 0 ? 0.4 : -0.4) + 0.01 * gauss(rng);
    const MeanEstimate e = estimate_mean(x);
    EXPECT_LT(e.sem, 0.01) << n << " samples";  // the plain sigma / sqrt(n) would be 0.04
    covered += std::fabs(e.mean - 1.0) <= 2.0 * e.sem;
  }
  EXPECT_GE(covered, trials * 92 / 100);
}

TEST(Stationarity, TheFittedTransientLeftInAWindowIsTheTrueOne) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // An exponential approach and a decaying beat (the enclosure's free motion
  // against the drive), each with noise of 0.2 % of the mean.
  struct Case {
    double amplitude, decay, beat;
  };
  for (const Case c : {Case{-0.3, 4.0, 0.0}, Case{0.2, 8.0, 0.0}, Case{0.1, 6.0, 0.6}}) {
    const std::size_t n = 40, from = 15;
    std::vector<double> x(n);
    double exact = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double transient = c.amplitude * std::exp(-static_cast<double>(k) / c.decay) * std::cos(c.beat * k);
      x[k] = 1.0 + transient + 0.002 * gauss(rng);
      if (k >= from) exact += transient / static_cast<double>(n - from);
    }
    const TransientEstimate e = fit_transient(x, from);
    EXPECT_NEAR(e.remaining, exact, 3.0 * e.remaining_sem + 2e-4) << "amplitude " << c.amplitude;
    EXPECT_LT(e.remaining_sem, 0.3 * std::fabs(exact)) << "amplitude " << c.amplitude;
    EXPECT_TRUE(e.significant());
    EXPECT_NEAR(e.asymptote, 1.0, 3e-3);
  }
}

TEST(Stationarity, NoTransientIsFoundInStationaryNoiseBeyondItsStandardError) {
  std::mt19937_64 rng(14);
  int significant = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    const TransientEstimate e = fit_transient(ar1(40, 1.0, 0.01, 0.3, rng), 20);
    significant += e.significant();
  }
  // The best of a grid of fits finds some transient in noise; it is
  // significant in a minority of series, which then run another block.
  std::printf("significant %d of %d\n", significant, trials);
  EXPECT_LT(significant, trials / 4);
}

TEST(Stationarity, TrendSlopeAndItsErrorOnCorrelatedNoise) {
  std::mt19937_64 rng(15);
  int beyond_three = 0;
  const int trials = 1000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x = ar1(60, 1.0, 0.01, 0.5, rng);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += 1e-4 * static_cast<double>(k);
    const Trend trend = linear_trend(x);
    beyond_three += std::fabs(trend.slope - 1e-4) > 3.0 * trend.slope_sem;
  }
  // Three standard errors are exceeded in 0.3 % of Gaussian cases; the
  // estimated correlation of 60 samples lets a few more through.
  EXPECT_LT(beyond_three, trials / 50);
}

// A point's cycles: amplitude and each energy account following `shape`
// (1 when stationary) with independent noise of relative size `noise`.
template <class Shape>
std::vector<CycleRecord> damper_cycles(std::size_t n, Shape shape, double noise, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<CycleRecord> cycles(n);
  double stored = 0;
  for (std::size_t k = 0; k < n; ++k) {
    CycleRecord& c = cycles[k];
    const double s = shape(static_cast<double>(k));
    c.z_amp = 0.032 * s * (1.0 + noise * gauss(rng));
    c.E_coll = 2.8 * s * s * (1.0 + noise * gauss(rng));
    c.E_fric = 4.6 * s * s * (1.0 + noise * gauss(rng));
    c.E_coll_wall = 0.3 * c.E_coll, c.E_fric_wall = 0.3 * c.E_fric;
    c.E_dashpot = 2.3 * s * s * (1.0 + noise * gauss(rng));
    stored = 10.0 * s * s * (1.0 + noise * gauss(rng));  // the enclosure's energy at a cycle's end follows its amplitude
    c.stored = stored, c.grains_stored = 0.1 * stored;
    c.W_base = c.E_coll + c.E_fric + c.E_dashpot + (k > 0 ? c.stored - cycles[k - 1].stored : 0.0);
    c.W_grains = c.E_coll + c.E_fric;
  }
  return cycles;
}

// The first multiple of 5 cycles at which the test accepts, or 0.
std::size_t accepted_at(const std::vector<CycleRecord>& all, double tolerance, StationarityVerdict* verdict) {
  for (std::size_t n = minimum_window_cycles; n <= all.size(); n += 5) {
    *verdict = judge_stationarity(std::span(all).first(n), 5, tolerance, false, true);
    if (verdict->status == Stationarity::stationary) return n;
  }
  return 0;
}

TEST(Stationarity, AnExponentialApproachIsRefusedUntilItHasDecayed) {
  // The optimum's approach: 5 % below its stationary amplitude, decaying in
  // 4 to 12 cycles, per-cycle noise 0.2 % (as measured there).
  const double tolerance = 0.01;
  for (const double decay : {4.0, 8.0, 12.0}) {
    std::mt19937_64 rng(16 + static_cast<unsigned>(decay));
    auto shape = [&](double k) { return 1.0 - 0.05 * std::exp(-k / decay); };
    const std::vector<CycleRecord> cycles = damper_cycles(400, shape, 0.002, rng);
    StationarityVerdict v;
    const std::size_t n = accepted_at(cycles, tolerance, &v);
    ASSERT_GT(n, 0u) << "decay " << decay;
    // What the accepted window still holds of the transient, exactly.
    double left = 0;
    for (std::size_t k = v.window_start; k < n; ++k) left += 1.0 - shape(static_cast<double>(k));
    left /= static_cast<double>(n - v.window_start);
    EXPECT_LT(left, 0.2 * tolerance) << "decay " << decay << ", accepted at " << n;
    EXPECT_NEAR(v.response.mean, 0.032, tolerance * 0.032) << "decay " << decay;
    EXPECT_NEAR(v.dissipation.mean, 7.4, tolerance * 7.4) << "decay " << decay;
  }
}

TEST(Stationarity, ADecayingBeatIsRefusedUntilItHasDecayed) {
  // The enclosure's free motion beating against the drive off resonance:
  // the amplitude swings by 10 %, decaying in 9 cycles (2M/C at 15 Hz).
  const double tolerance = 0.01;
  std::mt19937_64 rng(19);
  auto shape = [](double k) { return 1.0 + 0.1 * std::exp(-k / 9.0) * std::cos(0.7 * k); };
  const std::vector<CycleRecord> cycles = damper_cycles(400, shape, 0.002, rng);
  StationarityVerdict v;
  const std::size_t n = accepted_at(cycles, tolerance, &v);
  ASSERT_GT(n, 0u);
  double left = 0;
  for (std::size_t k = v.window_start; k < n; ++k) left += shape(static_cast<double>(k)) - 1.0;
  left /= static_cast<double>(n - v.window_start);
  EXPECT_LT(std::fabs(left), 0.2 * tolerance) << "accepted at " << n;
}

TEST(Stationarity, StationaryCorrelatedNoiseIsAcceptedWithACoveringUncertainty) {
  // An irregular response: 3 % per-cycle scatter, correlated over about
  // 3 cycles; accepted once two standard errors are within 2 %, and the
  // interval covers the true mean in about 95 % of points.
  const double tolerance = 0.02;
  std::mt19937_64 rng(20);
  const int trials = 300;
  int accepted = 0, covered = 0;
  for (int t = 0; t < trials; ++t) {
    const std::vector<double> noise = ar1(400, 0.0, 0.03, 0.5, rng);
    std::vector<CycleRecord> cycles = damper_cycles(400, [](double) { return 1.0; }, 0.0, rng);
    for (std::size_t k = 0; k < cycles.size(); ++k) {
      cycles[k].z_amp *= 1.0 + noise[k];
      cycles[k].E_coll *= 1.0 + noise[k], cycles[k].E_fric *= 1.0 + noise[k];
    }
    StationarityVerdict v;
    if (accepted_at(cycles, tolerance, &v) == 0) continue;
    ++accepted;
    covered += std::fabs(v.response.mean - 0.032) <= 2.0 * v.response.sem;
  }
  EXPECT_GE(accepted, trials * 95 / 100);
  // Stopping when the interval first looks narrow enough favours
  // underestimated errors; the band allows for it.
  std::printf("covered %d of %d\n", covered, accepted);
  EXPECT_GE(static_cast<double>(covered) / accepted, 0.88);
}

TEST(Stationarity, AnElasticBedThatKeepsTakingUpEnergyIsNotStationary) {
  // No dissipation in the grains, the amplitude steady, and the bed taking
  // up 0.6 J a cycle (the paper's optimum with gamma_n = gamma_t = 0).
  std::mt19937_64 rng(21);
  std::vector<CycleRecord> cycles = damper_cycles(200, [](double) { return 1.0; }, 0.002, rng);
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    cycles[k].E_coll = cycles[k].E_fric = cycles[k].E_coll_wall = cycles[k].E_fric_wall = 0.0;
    cycles[k].grains_stored = 0.6 * static_cast<double>(k);
    cycles[k].stored += cycles[k].grains_stored;
  }
  for (const std::size_t n : {20u, 60u, 200u}) {
    const StationarityVerdict v = judge_stationarity(std::span(cycles).first(n), 5, 0.01, false, true);
    EXPECT_EQ(v.status, Stationarity::energy) << n << " cycles: " << v.reason;
  }
}

TEST(Stationarity, ABlockLongerThanTheWindowJudgesEveryCycleCount) {
  // run.block_cycles = 100 and 130 cycles (a run.max_cycles that is not a
  // multiple of it): the only cut is 0, and a steady series passes.
  std::mt19937_64 rng(24);
  const std::vector<CycleRecord> cycles = damper_cycles(130, [](double) { return 1.0; }, 0.002, rng);
  for (const std::size_t block : {1u, 7u, 100u, 1000u}) {
    const StationarityVerdict v = judge_stationarity(cycles, block, 0.01, false, true);
    EXPECT_EQ(v.status, Stationarity::stationary) << "block " << block << ": " << v.reason;
    EXPECT_LE(v.window_start, cycles.size() / 2);
  }
}

TEST(Stationarity, ASlowDriftIsNotAcceptedOnALateShortWindow) {
  // A drift of 1e-4 of the mean a cycle (4 % over 400 cycles) under 0.2 %
  // noise: the cut stops at half the cycles, and no window is stationary.
  std::mt19937_64 rng(25);
  const std::vector<CycleRecord> cycles =
      damper_cycles(400, [](double k) { return 1.0 + 1e-4 * k; }, 0.002, rng);
  const StationarityVerdict v = judge_stationarity(cycles, 5, 0.01, false, true);
  EXPECT_NE(v.status, Stationarity::stationary) << "window from " << v.window_start;
  EXPECT_LE(v.window_start, 200u);
}

TEST(Stationarity, FewerCyclesThanTheTestNeedsAreNotJudged) {
  std::mt19937_64 rng(22);
  const std::vector<CycleRecord> cycles = damper_cycles(minimum_window_cycles - 1, [](double) { return 1.0; },
                                                        0.0, rng);
  EXPECT_EQ(judge_stationarity(cycles, 5, 0.01, false, true).status, Stationarity::short_run);
}

}  // namespace
}  // namespace pdem::damper
