// SPDX-License-Identifier: MIT
#include "stationarity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <numbers>
#include <vector>

namespace pdem::damper {
namespace {

double mean_of(std::span<const double> x) {
  double sum = 0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

// The Student-t 97.5 % quantile for nu degrees of freedom: the exact
// values at nu = 1 to 5, interpolated linearly between them (and 12.706
// below 1), and the Cornish-Fisher expansion about the normal quantile
// beyond (within 0.1 % of the exact value from nu = 5 on).
double student_t_975(double nu) {
  constexpr double exact[] = {12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836};
  if (!(nu > 1.0)) return exact[0];
  if (nu < 5.0) {
    const auto k = static_cast<std::size_t>(nu);  // 1 to 4
    const double share = nu - static_cast<double>(k);
    return exact[k - 1] + share * (exact[k] - exact[k - 1]);
  }
  const double z = 1.959963984540054;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * nu) + (5 * z5 + 16 * z3 + 3 * z) / (96 * nu * nu) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * nu * nu * nu);
}

// Least squares of x on the columns of `basis` (n x p): coefficients,
// residuals' sum of squares, and the inverse of the normal matrix.
struct Fit {
  Eigen::VectorXd coefficients;
  double residual_squares = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd inverse_normal;
  std::vector<double> residuals;
};

Fit least_squares(const Eigen::MatrixXd& basis, std::span<const double> x) {
  const Eigen::Map<const Eigen::VectorXd> y(x.data(), static_cast<Eigen::Index>(x.size()));
  const Eigen::MatrixXd normal = basis.transpose() * basis;
  const Eigen::LDLT<Eigen::MatrixXd> solver(normal);
  Fit fit;
  if (solver.info() != Eigen::Success || !(solver.rcond() > 1e-12)) return fit;
  fit.coefficients = solver.solve(basis.transpose() * y);
  const Eigen::VectorXd residual = y - basis * fit.coefficients;
  fit.residual_squares = residual.squaredNorm();
  fit.inverse_normal = solver.solve(Eigen::MatrixXd::Identity(normal.rows(), normal.cols()));
  fit.residuals.assign(residual.data(), residual.data() + residual.size());
  return fit;
}

}  // namespace

namespace {

// The variance of a series' mean from its autocovariances gamma_k (1/n
// normalised, about the sample mean), summed by Geyer's initial monotone
// sequence (Statist. Sci. 7, 473 (1992)): pairs of lags while their sum
// stays positive and falls, which keeps the noisy tail out. About the
// sample mean every gamma_k is low by the mean's own variance V, so the
// sum S over lags -M..M is n V - (2M + 1) V to first order, and
// V = S / (n - 2M - 1) (the correction matters at the 20 to 40 cycles a
// point measures over; the taper (1 - k / n) of the 1/n-normalised gamma_k
// is left uncorrected).
double variance_of_mean(std::span<const double> x) {
  const std::size_t n = x.size();
  const double m = mean_of(x);
  auto autocovariance = [&](std::size_t lag) {
    double sum = 0;
    for (std::size_t i = 0; i + lag < n; ++i) sum += (x[i] - m) * (x[i + lag] - m);
    return sum / static_cast<double>(n);
  };
  const double variance = autocovariance(0);
  if (!(variance > 0.0)) return 0.0;
  double sum = -variance, previous_pair = std::numeric_limits<double>::infinity();
  std::size_t last_lag = 0;
  for (std::size_t lag = 0; lag + 1 < n / 2; lag += 2) {
    double pair = autocovariance(lag) + autocovariance(lag + 1);
    if (!(pair > 0.0)) break;
    pair = std::min(pair, previous_pair);
    sum += 2.0 * pair;
    previous_pair = pair;
    last_lag = lag + 1;
  }
  const double count = static_cast<double>(n), lags = static_cast<double>(2 * last_lag + 1);
  // lags <= n - 2 (the pairs stop before n / 2), so the divisor is at least 2.
  const double v = std::max(sum, 0.0) / (count - lags);
  // An alternating series (a bed that repeats every two cycles) has a
  // nearly exact mean: at least the end effect of an odd window, gamma_0 / n^2.
  return std::max(v, variance / (count * count));
}

}  // namespace

double integrated_autocorrelation_time(std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < 4) return 1.0;
  const double m = mean_of(x);
  double squares = 0;
  for (const double v : x) squares += (v - m) * (v - m);
  if (!(squares > 0.0)) return 1.0;
  const double count = static_cast<double>(n);
  // V = gamma_0 tau / n, with gamma_0 the 1/n-normalised variance.
  return std::clamp(variance_of_mean(x) * count * count / squares, 1.0 / count, count);
}

MeanEstimate estimate_mean(std::span<const double> x) {
  MeanEstimate e;
  const std::size_t n = x.size();
  if (n == 0) return e;
  e.mean = mean_of(x);
  if (n < 2) return e;
  double squares = 0;
  for (const double v : x) squares += (v - e.mean) * (v - e.mean);
  e.spread = std::sqrt(squares / static_cast<double>(n - 1));
  e.tau = integrated_autocorrelation_time(x);
  const double count = static_cast<double>(n);
  const double widening = student_t_975(count / e.tau - 1.0) / 1.959963984540054;
  e.sem = std::sqrt(squares / count * e.tau / count) * widening;
  return e;
}

bool TransientEstimate::significant() const { return std::fabs(remaining) > 2.0 * remaining_sem; }

namespace {

// The approach's shape: x_k = c + r^k (a cos(theta k) + b sin(theta k)),
// r = exp(-1 / decay); a plain exponential where theta = 0 (no b).
struct Approach {
  double decay, phase;
  bool beat() const { return phase != 0.0; }
};

Fit fit_approach(std::span<const double> x, const Approach& shape) {
  const auto rows = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd basis(rows, shape.beat() ? 3 : 2);
  const double rate = std::exp(-1.0 / shape.decay);
  double power = 1.0;
  for (Eigen::Index k = 0; k < rows; ++k, power *= rate) {
    basis(k, 0) = 1.0;
    basis(k, 1) = power * std::cos(shape.phase * static_cast<double>(k));
    if (shape.beat()) basis(k, 2) = power * std::sin(shape.phase * static_cast<double>(k));
  }
  return least_squares(basis, x);
}

// Golden-section search of f over [low, high] for its least value.
template <class F>
double golden_minimum(F f, double low, double high) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = low, b = high, c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 40 && b - a > 1e-6 * (std::fabs(a) + std::fabs(b) + 1e-12); ++i) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - ratio * (b - a), fc = f(c);
    else a = c, c = d, fc = fd, d = a + ratio * (b - a), fd = f(d);
  }
  return fc < fd ? c : d;
}

}  // namespace

TransientEstimate fit_transient(std::span<const double> x, std::size_t from) {
  TransientEstimate e;
  const std::size_t n = x.size();
  e.asymptote = n > 0 ? mean_of(x) : 0.0;
  e.remaining_sem = std::numeric_limits<double>::infinity();
  if (n < 8 || from >= n) return e;
  // A grid of decay times from half a sample to the series' length, a
  // factor 10^(1/16) apart, and of beats from 0 (a plain exponential) to a
  // quarter turn a sample; then the best refined by golden sections.
  const double decay_step = std::pow(10.0, 1.0 / 16.0);
  constexpr int beat_phases = 9;
  const double phase_step = 0.5 * std::numbers::pi / (beat_phases - 1);
  const double longest = static_cast<double>(n);
  Approach best{0.5, 0.0};
  double least = std::numeric_limits<double>::infinity();
  for (double decay = 0.5; decay <= longest; decay *= decay_step)
    for (int j = 0; j < beat_phases; ++j) {
      const Approach shape{decay, phase_step * j};
      const double squares = fit_approach(x, shape).residual_squares;
      if (squares < least) least = squares, best = shape;
    }
  if (!std::isfinite(least)) return e;
  for (int round = 0; round < 2; ++round) {
    const double log_decay = golden_minimum(
        [&](double l) { return fit_approach(x, {std::exp(l), best.phase}).residual_squares; },
        std::log(best.decay / decay_step), std::log(std::min(best.decay * decay_step, longest)));
    best.decay = std::exp(log_decay);
    if (!best.beat()) break;
    best.phase = golden_minimum([&](double p) { return fit_approach(x, {best.decay, p}).residual_squares; },
                                std::max(best.phase - phase_step, 1e-3), best.phase + phase_step);
  }
  const Fit fit = fit_approach(x, best);
  if (!std::isfinite(fit.residual_squares)) return e;
  const double a = fit.coefficients(1), b = best.beat() ? fit.coefficients(2) : 0.0;

  // The remaining part and its gradient in the parameters (a, b, ln decay,
  // phase); the covariance from the model's Jacobian (Gauss-Newton), so
  // that the uncertainty of the decay time, which the extrapolation is most
  // sensitive to, is in it.
  const std::size_t parameters = best.beat() ? 5 : 3;
  Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(parameters));
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameters));
  const double window = static_cast<double>(n - from);
  double remaining = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double kk = static_cast<double>(k), power = std::exp(-kk / best.decay);
    const double cosine = std::cos(best.phase * kk), sine = std::sin(best.phase * kk);
    const double transient = power * (a * cosine + b * sine);
    Eigen::VectorXd row(static_cast<Eigen::Index>(parameters));
    row(0) = 1.0, row(1) = power * cosine;
    if (best.beat()) {
      row(2) = power * sine;
      row(3) = kk / best.decay * transient;
      row(4) = kk * power * (b * cosine - a * sine);
    } else {
      row(2) = kk / best.decay * transient;
    }
    jacobian.row(static_cast<Eigen::Index>(k)) = row.transpose();
    if (k >= from) {
      remaining += transient / window;
      gradient.tail(parameters - 1) += row.tail(parameters - 1) / window;
    }
  }
  const double residual_variance = fit.residual_squares / static_cast<double>(n - parameters) *
                                   integrated_autocorrelation_time(fit.residuals);
  const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
  const Eigen::MatrixXd covariance =
      residual_variance * normal.completeOrthogonalDecomposition().pseudoInverse();
  e.asymptote = fit.coefficients(0);
  e.decay = best.decay;
  e.remaining = remaining;
  e.remaining_sem = std::sqrt(std::max(0.0, gradient.dot(covariance * gradient)));
  return e;
}

Trend linear_trend(std::span<const double> x) {
  Trend t;
  const std::size_t n = x.size();
  if (n < 3) {
    t.slope_sem = std::numeric_limits<double>::infinity();
    return t;
  }
  const double centre = 0.5 * static_cast<double>(n - 1), m = mean_of(x);
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dk = static_cast<double>(k) - centre;
    sxx += dk * dk, sxy += dk * (x[k] - m);
  }
  t.slope = sxy / sxx;
  std::vector<double> residuals(n);
  double squares = 0;
  for (std::size_t k = 0; k < n; ++k) {
    residuals[k] = x[k] - m - t.slope * (static_cast<double>(k) - centre);
    squares += residuals[k] * residuals[k];
  }
  const double tau = integrated_autocorrelation_time(residuals);
  const double variance = squares / static_cast<double>(n - 2) * tau;
  // Widened as the mean's error is (estimate_mean), for nu = n / tau - 2.
  t.slope_sem = std::sqrt(variance / sxx) * student_t_975(static_cast<double>(n) / tau - 2.0) / 1.959963984540054;
  return t;
}

const char* stationarity_name(Stationarity s) {
  switch (s) {
    case Stationarity::stationary: return "stationary";
    case Stationarity::imprecise: return "imprecise";
    case Stationarity::transient: return "transient";
    case Stationarity::trend: return "trend";
    case Stationarity::energy: return "energy";
    case Stationarity::short_run: return "short";
  }
  return "short";
}

namespace {

std::string percent(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100.0 * value);
  return text;
}

// The transient that fits over the whole series and over its later part
// leave in the window's mean: a fit from the start sees the approach best,
// one over the window sees what is left in it. The one that fails (told
// from its noise and beyond `limit` in size) counts, the largest of those;
// where none fails, the one that stands furthest beyond its noise.
TransientEstimate worse_transient(std::span<const double> x, std::size_t window_start, double limit) {
  TransientEstimate worst;
  worst.remaining_sem = std::numeric_limits<double>::infinity();
  bool worst_fails = false;
  double worst_excess = -std::numeric_limits<double>::infinity();
  for (const std::size_t fit_start : {std::size_t{0}, window_start / 2, window_start}) {
    const TransientEstimate e = fit_transient(x.subspan(fit_start), window_start - fit_start);
    const bool fails = e.significant() && std::fabs(e.remaining) > limit;
    const double excess = fails ? std::fabs(e.remaining) : std::fabs(e.remaining) - 2.0 * e.remaining_sem;
    if ((fails && !worst_fails) || (fails == worst_fails && excess > worst_excess))
      worst = e, worst_fails = fails, worst_excess = excess;
    if (window_start == 0) break;
  }
  return worst;
}

// The test over the window [d, n) (docs/stationarity.md, steps 1 to 4).
StationarityVerdict judge_window(std::span<const CycleRecord> cycles, std::size_t d, double tolerance,
                                 bool prescribed, bool grains) {
  StationarityVerdict v;
  v.window_start = d;
  const std::size_t n = cycles.size(), length = n - d;
  auto column = [&](double CycleRecord::*field) {
    std::vector<double> c(n);
    for (std::size_t k = 0; k < n; ++k) c[k] = cycles[k].*field;
    return c;
  };
  const std::vector<double> response = column(prescribed ? &CycleRecord::W_base : &CycleRecord::z_amp);
  std::vector<double> dissipation(n);
  for (std::size_t k = 0; k < n; ++k) dissipation[k] = cycles[k].grains_dissipation();
  const std::span<const double> response_all(response), dissipation_all(dissipation);
  const double allowed = 0.1 * tolerance;  // of a mean, for what is left of a transient or a trend
  v.response = estimate_mean(response_all.subspan(d));
  v.dissipation = estimate_mean(dissipation_all.subspan(d));
  v.response_transient = worse_transient(response_all, d, allowed * std::fabs(v.response.mean));
  v.dissipation_transient =
      grains ? worse_transient(dissipation_all, d, allowed * std::fabs(v.dissipation.mean)) : TransientEstimate{};
  auto fail = [&](Stationarity status, std::string reason) {
    if (v.status == Stationarity::stationary) {
      v.status = status;
      v.reason = std::move(reason);
    }
  };
  v.status = Stationarity::stationary;
  // (1) The transient left in the window's means, where the fit tells it
  // from the noise.
  auto judge_transient = [&](const char* name, const TransientEstimate& t, double mean) {
    if (t.significant() && std::fabs(t.remaining) > allowed * std::fabs(mean))
      fail(Stationarity::transient, std::string("the transient left in ") + name + "'s mean is " +
                                        percent(t.remaining / mean) + " (decay " + std::to_string(t.decay) +
                                        " cycles), above a tenth of run.tolerance");
  };
  judge_transient(prescribed ? "W_base" : "z_amp", v.response_transient, v.response.mean);
  if (grains) judge_transient("E_coll + E_fric", v.dissipation_transient, v.dissipation.mean);

  // (2) No trend in any channel across the window, where it stands beyond
  // the noise (three standard errors: seven channels are tested) and
  // changes a mean by more than a tenth of the tolerance over the window.
  const double grains_scale = std::fabs(v.dissipation.mean);
  struct Channel {
    const char* name;
    double CycleRecord::*field;
    bool own_scale;  // judged against its own mean, else against the grains' dissipation
  };
  const Channel channels[] = {{"z_amp", &CycleRecord::z_amp, true},          {"W_base", &CycleRecord::W_base, true},
                              {"E_dashpot", &CycleRecord::E_dashpot, true},  {"E_coll", &CycleRecord::E_coll, false},
                              {"E_fric", &CycleRecord::E_fric, false},       {"E_coll_wall", &CycleRecord::E_coll_wall, false},
                              {"E_fric_wall", &CycleRecord::E_fric_wall, false}};
  for (const Channel& c : channels) {
    const std::vector<double> series = column(c.field);
    const std::span<const double> window = std::span<const double>(series).subspan(d);
    const Trend t = linear_trend(window);
    const double scale = c.own_scale ? std::fabs(estimate_mean(window).mean) : grains_scale;
    const double change = std::fabs(t.slope) * static_cast<double>(length);
    if (std::fabs(t.slope) > 3.0 * t.slope_sem && change > allowed * scale)
      fail(Stationarity::trend, std::string(c.name) + " drifts by " + percent(change / scale) +
                                    " across the window, above a tenth of run.tolerance");
  }

  // A step within the window (a bed leaving a long-lived state for
  // another) inflates the residuals' correlation, and with it the slope's
  // error: the window's halves are compared as well, each with its own
  // standard error.
  auto judge_halves = [&](const char* name, std::span<const double> window, double mean) {
    const std::size_t half = window.size() / 2;
    const MeanEstimate first = estimate_mean(window.first(half)), second = estimate_mean(window.subspan(half));
    const double step = std::fabs(second.mean - first.mean);
    if (step > 3.0 * std::hypot(first.sem, second.sem) && step > allowed * std::fabs(mean))
      fail(Stationarity::trend, std::string(name) + "'s window halves differ by " + percent(step / std::fabs(mean)) +
                                    ", beyond three standard errors and a tenth of run.tolerance");
  };
  judge_halves(prescribed ? "W_base" : "z_amp", response_all.subspan(d), v.response.mean);
  if (grains) judge_halves("E_coll + E_fric", dissipation_all.subspan(d), v.dissipation.mean);

  // (3) The stored energy: its change per cycle against what the grains
  // dissipate in a cycle (with no grains, against the base's work). A bed
  // that dissipates nothing and keeps taking up energy never passes.
  const std::vector<double> work = column(&CycleRecord::W_base);
  const double energy_scale = grains ? grains_scale : std::fabs(mean_of(std::span<const double>(work).subspan(d)));
  const std::vector<double> stored = column(&CycleRecord::stored), grains_stored = column(&CycleRecord::grains_stored);
  v.stored_trend = linear_trend(std::span<const double>(stored).subspan(d));
  for (const auto& [name, series] : {std::pair{"the stored energy", &stored}, std::pair{"the grains' energy", &grains_stored}}) {
    const Trend t = linear_trend(std::span<const double>(*series).subspan(d));
    if (std::fabs(t.slope) > 3.0 * t.slope_sem && std::fabs(t.slope) > allowed * energy_scale) {
      char text[160];
      std::snprintf(text, sizeof text, "%s changes by %.3g J a cycle against %.3g J a cycle %s", name, t.slope,
                    energy_scale, grains ? "dissipated by the grains" : "of the base's work");
      fail(Stationarity::energy, text);
    }
  }

  // (4) The means' accuracy: two standard errors and what is left of the
  // transient within the tolerance.
  auto judge_precision = [&](const char* name, const MeanEstimate& m, const TransientEstimate& t) {
    const double error = 2.0 * m.sem + (t.significant() ? std::fabs(t.remaining) : 0.0);
    v.precision_ratio = std::max(v.precision_ratio, error / (tolerance * std::fabs(m.mean)));
    // Stopping at the first check whose error looks small enough favours
    // windows whose spread came out low; where the error is what decides,
    // it is trusted from minimum_effective_samples on.
    const bool decides = error > 0.5 * tolerance * std::fabs(m.mean);
    const bool trusted = static_cast<double>(length) / m.tau >= minimum_effective_samples;
    v.trusted_error = v.trusted_error && trusted;
    if (decides && !trusted)
      fail(Stationarity::imprecise, std::string(name) + "'s standard error rests on " +
                                        std::to_string(static_cast<double>(length) / m.tau) +
                                        " effective cycles, fewer than the test trusts");
    else if (error > tolerance * std::fabs(m.mean))
      fail(Stationarity::imprecise, std::string(name) + " is known to " + percent(error / std::fabs(m.mean)) +
                                        " (two standard errors and the transient left), above run.tolerance");
  };
  judge_precision(prescribed ? "W_base" : "z_amp", v.response, v.response_transient);
  if (grains) judge_precision("E_coll + E_fric", v.dissipation, v.dissipation_transient);
  return v;
}

}  // namespace

StationarityVerdict judge_stationarity(std::span<const CycleRecord> cycles, std::size_t block, double tolerance,
                                       bool prescribed, bool grains) {
  const std::size_t n = cycles.size();
  if (n < minimum_window_cycles) {
    StationarityVerdict v;
    v.reason = "fewer than " + std::to_string(minimum_window_cycles) + " cycles";
    return v;
  }
  // The cut: the earliest multiple of `block` (at most half the cycles,
  // and leaving at least minimum_window_cycles) from which the window
  // passes steps 1 to 3, else the latest. Cutting no
  // more than that keeps the window long, and keeps a cut from choosing a
  // quiet stretch of stationary noise (the window is never chosen for its
  // precision: that would favour windows whose spread came out low).
  block = std::max<std::size_t>(block, 1);
  StationarityVerdict v;
  for (std::size_t d = 0; d <= n / 2 && d + minimum_window_cycles <= n; d += block) {
    v = judge_window(cycles, d, tolerance, prescribed, grains);
    if (v.stationary()) break;
  }
  return v;
}

}  // namespace pdem::damper
