#include "measurement.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "sdof.hpp"
#include "wall_clock.hpp"

namespace pdem::damper {
namespace {

struct CycleSample {
  double amplitude;  // (max z - min z) / 2
  DamperLedger ledger;  // at the end of the cycle
  double force_cos, force_sin;  // integrals over the cycle of F cos(w t) and F sin(w t), N s
};

// |change of stored energy| / |work put in| between two ledgers (0 when
// neither changed).
double stored_change_ratio(const DamperLedger& begin, const DamperLedger& end) {
  const double stored = std::fabs(end.stored() - begin.stored());
  const double work = std::fabs(end.base_work - begin.base_work);
  return stored == 0.0 ? 0.0 : stored / work;
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t k = from; k < to; ++k) sum += v[k];
  return sum / static_cast<double>(to - from);
}

}  // namespace

PointResult measure_stationary(Damper& damper, double frequency, const BlockReport& report, DriveStart start) {
  const auto started = std::chrono::steady_clock::now();
  const Scene& scene = damper.scene();
  if (start == DriveStart::continued)
    damper.continue_drive(frequency);
  else
    damper.start_drive(frequency);
  const bool prescribed = scene.drive.mode == "prescribed";
  const double omega = 2.0 * std::numbers::pi * frequency;
  const std::int64_t block = scene.run.block_cycles;
  const std::int64_t max_cycles = std::max(scene.run.max_cycles, 3 * block);

  std::vector<CycleSample> cycles;
  // The quantity judged per cycle: the enclosure's amplitude (spring mode) or,
  // where the amplitude is imposed (prescribed mode), the work done on the grains.
  std::vector<double> amplitudes, judged;
  std::vector<double> sum{0.0}, sum_squares{0.0};  // prefix sums of judged
  std::int64_t window_start = 0;
  const DamperLedger at_start = damper.ledger();
  PointResult r;
  r.f = frequency;
  struct Statistics { double mean, standard_error; };
  auto statistics = [&](std::int64_t from, std::int64_t to) {
    const double count = static_cast<double>(to - from);
    const double m = (sum[to] - sum[from]) / count;
    const double squares = std::max(0.0, (sum_squares[to] - sum_squares[from]) - count * m * m);
    return Statistics{m, count > 1 ? std::sqrt(squares / (count - 1) / count) : 0.0};
  };
  while (static_cast<std::int64_t>(cycles.size()) < max_cycles) {
    check_wall_time(scene.run.max_wall_time);
    double z_min = damper.enclosure_height(), z_max = z_min;
    double force_cos = 0, force_sin = 0;
    for (std::int64_t s = 0; s < damper.steps_per_cycle(); ++s) {
      damper.step();
      const double z = damper.enclosure_height();
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
      // Rectangle rule over a whole period: spectrally accurate for a periodic integrand.
      const double phase = omega * damper.time();
      // The step's impulse: the force's, and the walls' onset impulses.
      const double impulse = damper.wall_force_on_grains() * damper.dt() + damper.wall_onset_impulse_on_grains();
      force_cos += impulse * std::cos(phase);
      force_sin += impulse * std::sin(phase);
    }
    const DamperLedger previous_end = cycles.empty() ? at_start : cycles.back().ledger;
    cycles.push_back({0.5 * (z_max - z_min), damper.ledger(), force_cos, force_sin});
    amplitudes.push_back(cycles.back().amplitude);
    const double x = prescribed ? cycles.back().ledger.base_work - previous_end.base_work : cycles.back().amplitude;
    judged.push_back(x);
    sum.push_back(sum.back() + x);
    sum_squares.push_back(sum_squares.back() + x * x);
    const auto n = static_cast<std::int64_t>(cycles.size());
    if (n % block != 0 || n < 3 * block) continue;
    // The transient is cut where the remaining cycles' mean has the smallest
    // standard error (the MSER rule, White 1997), at most half of the run;
    // the rest is measured. Converged when that mean is known to the
    // tolerance (two standard errors) and the window's two halves agree
    // within the tolerance or their noise, so that no trend is left.
    double best = std::numeric_limits<double>::infinity();
    for (std::int64_t d = 0; d <= n / 2; d += block) {
      const double count = static_cast<double>(n - d);
      const double m = (sum[n] - sum[d]) / count;
      const double score = ((sum_squares[n] - sum_squares[d]) - count * m * m) / (count * count);
      if (score < best) best = score, window_start = d;
    }
    const Statistics window = statistics(window_start, n);
    const std::int64_t middle = window_start + (n - window_start) / 2;
    const Statistics first_half = statistics(window_start, middle), second_half = statistics(middle, n);
    const double drift = std::fabs(second_half.mean - first_half.mean);
    const double allowed = std::max(scene.run.tolerance * std::fabs(window.mean),
                                    2.0 * std::hypot(first_half.standard_error, second_half.standard_error));
    // Energy stationarity: over the window the stored energy must change by
    // little against the work put in (the beat of a slow transient can hold
    // the amplitude's mean still while energy still flows into storage).
    const DamperLedger& window_begin = window_start == 0 ? at_start : cycles[window_start - 1].ledger;
    const double stored_ratio = stored_change_ratio(window_begin, cycles.back().ledger);
    if (report) report(n, window.mean, 2.0 * window.standard_error / std::fabs(window.mean));
    if (2.0 * window.standard_error <= scene.run.tolerance * std::fabs(window.mean) && drift <= allowed &&
        stored_ratio <= scene.run.tolerance) {
      r.converged = true;
      break;
    }
  }

  // The measurement: the cycles after the cut transient.
  const auto n = static_cast<std::int64_t>(cycles.size());
  const std::int64_t measured = n - window_start;
  const std::size_t first = static_cast<std::size_t>(n - measured);
  const DamperLedger& begin = first == 0 ? at_start : cycles[first - 1].ledger;
  const DamperLedger& end = cycles.back().ledger;
  const double per_cycle = 1.0 / static_cast<double>(measured);
  r.z_amp = mean(amplitudes, first, cycles.size());
  double variance = 0;
  for (std::size_t k = first; k < cycles.size(); ++k) variance += std::pow(amplitudes[k] - r.z_amp, 2);
  r.z_amp_std = measured > 1 ? std::sqrt(variance / static_cast<double>(measured - 1)) : 0.0;
  r.cycles = n;
  r.measured_cycles = measured;
  r.E_coll = per_cycle * ((end.grains.collision_grain + end.grains.collision_wall) -
                          (begin.grains.collision_grain + begin.grains.collision_wall));
  r.E_fric = per_cycle * ((end.grains.friction_grain + end.grains.friction_wall) -
                          (begin.grains.friction_grain + begin.grains.friction_wall));
  r.E_coll_wall = per_cycle * (end.grains.collision_wall - begin.grains.collision_wall);
  r.E_fric_wall = per_cycle * (end.grains.friction_wall - begin.grains.friction_wall);
  r.E_dashpot = per_cycle * (end.dashpot - begin.dashpot);
  r.W_base = per_cycle * (end.base_work - begin.base_work);
  r.W_grains = per_cycle * (end.grains.wall_work - begin.grains.wall_work);
  r.stored_change = per_cycle * (end.stored() - begin.stored());
  r.stored_change_ratio = stored_change_ratio(begin, end);
  // M* = F0 / a0 with F0 = (2/T) int F e^{-i w t} dt and, for the enclosure's
  // motion, a0 = -A w^2 (prescribed); in spring mode the enclosure's own
  // amplitude z_amp stands for A (its phase is then not zero: M_eff and
  // M_loss are reported for prescribed mode only).
  if (prescribed) {
    double force_cos = 0, force_sin = 0;
    for (std::size_t k = first; k < cycles.size(); ++k) force_cos += cycles[k].force_cos, force_sin += cycles[k].force_sin;
    const double two_over_time = 2.0 * frequency * per_cycle;
    const double a0 = -scene.drive.amplitude * omega * omega;
    r.M_eff = two_over_time * force_cos / a0;
    r.M_loss = two_over_time * force_sin / a0;
  } else {
    r.M_eff = r.M_loss = std::nan("");
  }
  r.ledger_residual = end.residual();
  r.ledger_residual_ratio = end.base_work != 0.0 ? r.ledger_residual / std::abs(end.base_work) : 0.0;
  r.steps = n * damper.steps_per_cycle();
  r.dt = damper.dt();
  const double grains_mass = damper.grain_mass_total();
  r.z_amp_empty = scene.drive.amplitude * sdof_amplitude_ratio(scene.enclosure.mass, scene.enclosure.spring,
                                                                scene.enclosure.dashpot, frequency);
  r.z_amp_mass_corrected = scene.drive.amplitude * sdof_amplitude_ratio(scene.enclosure.mass + grains_mass,
                                                                         scene.enclosure.spring,
                                                                         scene.enclosure.dashpot, frequency);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

PointResult measure_from_settled(const Damper& settled, const SettleResult& settle, double frequency) {
  const auto started = std::chrono::steady_clock::now();
  Damper damper = settled;
  PointResult r = measure_stationary(damper, frequency);
  r.bed_height = settle.bed_height;
  r.bed_surface = settle.bed_surface;
  r.settled = settle.settled;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

PointResult run_point(const Scene& scene, double frequency, const BlockReport& report, const GrainsState* start,
                      GrainsState* end) {
  const auto started = std::chrono::steady_clock::now();
  check_point_budget(scene, frequency);
  Damper damper(scene, start);
  const SettleResult settled = damper.settle();
  PointResult r = measure_stationary(damper, frequency, report);
  r.bed_height = settled.bed_height;
  r.bed_surface = settled.bed_surface;
  r.settled = settled.settled;
  if (end != nullptr) *end = damper.grains_state();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace pdem::damper
