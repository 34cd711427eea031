// SPDX-License-Identifier: MIT
#pragma once
// The statistics of a point's per-cycle series (docs/stationarity.md): a
// mean with a standard error corrected for the correlation between cycles,
// the transient's approach fitted to the series and extrapolated into the
// measured window, and the trend across the window. Pure functions of a
// series, so that each is tested on synthetic series of known answer.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace pdem::damper {

// Integrated autocorrelation time of a series, in samples: 1 + 2 sum of its
// autocorrelations, summed by Geyer's initial monotone sequence (pairs of
// lags while their sum stays positive and falls) and corrected to first
// order for the bias that measuring about the sample mean gives short
// series; at most the series' length, and below 1 for a series that
// alternates (down to 1/n, the end effect of an odd window). 1 for fewer
// than 4 samples.
double integrated_autocorrelation_time(std::span<const double> x);

// The mean of a series and its standard error. sem = s sqrt(tau / n) with s
// the per-sample spread and tau the integrated autocorrelation time, widened
// by t(nu) / 1.96, the Student-t 97.5 % quantile of nu = n / tau - 1
// effective degrees of freedom over the normal one, so that mean +- 2 sem
// covers the series' true mean in about 95 % of cases.
struct MeanEstimate {
  double mean = 0;
  double spread = 0;  // per-sample standard deviation
  double tau = 1;     // integrated autocorrelation time, samples
  double sem = 0;     // standard error of the mean
};
MeanEstimate estimate_mean(std::span<const double> x);

// A transient's approach fitted to the whole series,
//   x_k = c + r^k (a cos(theta k) + b sin(theta k)),
// an exponential approach (theta = 0) or a decaying beat, by least squares
// over a grid of decay times (half a sample to the series' length) and beat
// phases (0 to pi/2 a sample) refined by golden sections, and
// extrapolated: `remaining` is the fitted transient's mean over the samples
// [from, n), the part of the transient that a mean over that window still
// holds, with its standard error (the fit's Gauss-Newton covariance, decay
// time and phase included, corrected for the residuals' correlation).
struct TransientEstimate {
  double asymptote = 0;     // c
  double decay = 0;         // 1 / -ln r, samples (0: no transient fitted)
  double remaining = 0;     // same unit as x
  double remaining_sem = 0;
  // |remaining| > 2 remaining_sem: the fit tells a transient from the noise.
  bool significant() const;
};
TransientEstimate fit_transient(std::span<const double> x, std::size_t from);

// Least-squares slope of a series against its sample number, with its
// standard error corrected for the residuals' correlation.
struct Trend {
  double slope = 0;  // unit of x per sample
  double slope_sem = 0;
};
Trend linear_trend(std::span<const double> x);

// One drive cycle of a point: the enclosure's amplitude, each ledger
// account's change within the cycle, and the stored energy at its end.
struct CycleRecord {
  double z_amp = 0;  // m, (max z - min z) / 2 within the cycle
  // J within the cycle (docs/output.md's fields of the same names).
  double E_coll = 0, E_fric = 0, E_coll_wall = 0, E_fric_wall = 0, E_dashpot = 0, W_base = 0, W_grains = 0;
  double stored = 0;         // J, the device's stored energy at the cycle's end, from the drive's baseline
  double grains_stored = 0;  // J, the grains' part of it
  double grains_dissipation() const { return E_coll + E_fric; }
};

// What a point's stationarity test decided over its cycles so far.
enum class Stationarity {
  stationary,  // no transient, trend or energy imbalance left, and z_amp and the grains' dissipation known to run.tolerance
  imprecise,   // stationary, but a mean's error (two standard errors) is above run.tolerance: an irregular response
  transient,   // the fitted transient still holds more than a tenth of run.tolerance of a mean
  trend,       // an energy channel or the amplitude still drifts across the window
  energy,      // the stored energy still changes, against the grains' own dissipation
  short_run,   // fewer cycles than the test needs
};
const char* stationarity_name(Stationarity s);

struct StationarityVerdict {
  Stationarity status = Stationarity::short_run;
  std::size_t window_start = 0;  // the cycles [window_start, n) are measured
  std::string reason;            // what failed, with its numbers; empty when stationary
  // Over the window: the judged response (z_amp, or in prescribed mode the
  // work per cycle) and the grains' dissipation per cycle.
  MeanEstimate response, dissipation;
  TransientEstimate response_transient, dissipation_transient;  // the worse of the fits, per series
  Trend stored_trend;  // J per cycle, the device's stored energy over the window
  // The larger of the judged means' errors over run.tolerance of them: the
  // window would need about this squared times its cycles to be precise.
  double precision_ratio = 0;
  bool trusted_error = true;  // every judged mean's error rests on minimum_effective_samples
  bool stationary() const { return status == Stationarity::stationary || status == Stationarity::imprecise; }
};

// The test of docs/stationarity.md over the cycles so far, the cut at a
// multiple of `block`, at most half of them, that leaves at least
// minimum_window_cycles. `prescribed`: the amplitude is
// imposed and the work per cycle is judged instead; `grains`: the scene has
// grains (else the stored energy is judged against the base's work).
StationarityVerdict judge_stationarity(std::span<const CycleRecord> cycles, std::size_t block, double tolerance,
                                       bool prescribed, bool grains);

// The fewest cycles the test measures over and judges: the optimum's
// per-cycle amplitude is correlated over about 9 cycles, which a window of
// 10 underestimates by half and one of 20 resolves (perf/results/stationarity-20261222.md).
inline constexpr std::size_t minimum_window_cycles = 20;
// The fewest effective samples (window over autocorrelation time) whose
// standard error the test stops on, where that error is what decides.
inline constexpr double minimum_effective_samples = 20;

}  // namespace pdem::damper
