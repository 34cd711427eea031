// SPDX-License-Identifier: MIT
#include "measurement.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "model_device.hpp"
#include "sdof.hpp"
#include "zero_restitution.hpp"
#include "wall_clock.hpp"

namespace pdem::damper {
namespace {

// |change of stored energy| / |work put in| between two ledgers (0 when
// neither changed).
double stored_change_ratio(const DamperLedger& begin, const DamperLedger& end) {
  const double stored = std::fabs(end.stored() - begin.stored());
  const double work = std::fabs(end.base_work - begin.base_work);
  return stored == 0.0 ? 0.0 : stored / work;
}

// One cycle's record from the ledgers at its start and end.
CycleRecord cycle_record(double z_amp, const DamperLedger& begin, const DamperLedger& end) {
  CycleRecord c;
  c.z_amp = z_amp;
  c.E_coll_wall = end.grains.collision_wall - begin.grains.collision_wall;
  c.E_fric_wall = end.grains.friction_wall - begin.grains.friction_wall;
  c.E_coll = end.grains.collision_grain - begin.grains.collision_grain + c.E_coll_wall;
  c.E_fric = end.grains.friction_grain - begin.grains.friction_grain + c.E_fric_wall;
  c.E_dashpot = end.dashpot - begin.dashpot;
  c.W_base = end.base_work - begin.base_work;
  c.W_grains = end.grains.wall_work - begin.grains.wall_work;
  c.stored = end.stored() - end.baseline_stored;
  c.grains_stored = end.grains.stored() - end.grains.baseline_stored;
  return c;
}

// The mean of one field over the cycles [from, n) with its standard error.
MeanEstimate field_mean(const std::vector<CycleRecord>& cycles, std::size_t from, double CycleRecord::*field) {
  std::vector<double> x;
  x.reserve(cycles.size() - from);
  for (std::size_t k = from; k < cycles.size(); ++k) x.push_back(cycles[k].*field);
  return estimate_mean(x);
}

// The zero-restitution model's stationary state at a cycle's start for
// this damper's settled bed (clearance L_z - h_bed, docs/paper.md), as a
// lumped start: the bed lifted as a block to the model's mass.
LumpedStart zero_restitution_start(Damper& damper, double frequency) {
  const ModelDevice model = model_device(damper.scene(), damper.bed_geometry().surface, std::nullopt);
  ZeroRestitutionSettings settings;
  settings.measured_cycles = 1;
  const ZeroRestitutionPoint p = solve_zero_restitution(model.device, frequency, settings);
  return {p.end_z, p.end_v, p.end_gap, p.end_u};
}

// An imprecise point stops once the cycles its error needs (its cut plus
// its window times the squared ratio of error to tolerance) exceed
// run.max_cycles this many times over: continuing would not reach it.
constexpr double hopeless_factor = 4.0;

}  // namespace

PointResult measure_stationary(Damper& damper, double frequency, const BlockReport& report, DriveStart start) {
  const auto started = std::chrono::steady_clock::now();
  const Scene& scene = damper.scene();
  const bool prescribed = scene.drive.mode == "prescribed";
  const bool grains = scene.grains.count > 0;
  PointResult r;
  r.f = frequency;
  if (start == DriveStart::continued) {
    damper.continue_drive(frequency);
    r.start = "continued";
  } else if (!prescribed && grains && scene.run.start == "zero-restitution") {
    damper.start_drive(frequency, zero_restitution_start(damper, frequency));
    r.start = "zero-restitution";
  } else {
    damper.start_drive(frequency);
    r.start = "linear";
  }
  const bool undamped_bed =
      grains && scene.contact.gamma_n == 0.0 && (scene.contact.gamma_t == 0.0 || scene.contact.mu == 0.0);
  const double omega = 2.0 * std::numbers::pi * frequency;
  const auto block = static_cast<std::size_t>(scene.run.block_cycles);
  const std::int64_t max_cycles =
      std::max(scene.run.max_cycles, static_cast<std::int64_t>(minimum_window_cycles));

  std::vector<CycleRecord>& cycles = r.per_cycle;
  std::vector<DamperLedger> ledgers{damper.ledger()};  // at the drive's start and each cycle's end
  // The integrals over each cycle of the walls' force on the grains times
  // cos(w t) and sin(w t), N s (prescribed mode's effective mass).
  std::vector<double> force_cos, force_sin;
  StationarityVerdict verdict;
  while (static_cast<std::int64_t>(cycles.size()) < max_cycles) {
    check_wall_time(scene.run.max_wall_time);
    double z_min = damper.enclosure_height(), z_max = z_min;
    double cycle_cos = 0, cycle_sin = 0;
    for (std::int64_t s = 0; s < damper.steps_per_cycle(); ++s) {
      damper.step();
      const double z = damper.enclosure_height();
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
      // Rectangle rule over a whole period: spectrally accurate for a periodic integrand.
      const double phase = omega * damper.time();
      // The step's impulse: the force's, and the walls' onset impulses.
      const double impulse = damper.wall_force_on_grains() * damper.dt() + damper.wall_onset_impulse_on_grains();
      cycle_cos += impulse * std::cos(phase);
      cycle_sin += impulse * std::sin(phase);
    }
    ledgers.push_back(damper.ledger());
    cycles.push_back(cycle_record(0.5 * (z_max - z_min), ledgers[ledgers.size() - 2], ledgers.back()));
    force_cos.push_back(cycle_cos);
    force_sin.push_back(cycle_sin);
    if (cycles.size() % block != 0 || cycles.size() < minimum_window_cycles) continue;
    verdict = judge_stationarity(cycles, block, scene.run.tolerance, prescribed, grains);
    if (report)
      report(static_cast<std::int64_t>(cycles.size()), verdict);
    if (verdict.status == Stationarity::stationary && !undamped_bed) break;
    // A bed that cannot dissipate (gamma_n = 0, and gamma_t = 0 or mu = 0)
    // has no energy balance to judge: nothing bounds the energy it takes up,
    // and one that keeps taking it up only heats until it blows the time
    // step. It stops at the first judged block from 40 cycles on, flagged.
    if (undamped_bed && cycles.size() >= 2 * minimum_window_cycles) break;
    // An irregular response whose error would need far more cycles than
    // run.max_cycles to reach the tolerance stops here, its error measured,
    // once a quarter of run.max_cycles has run and the error rests on
    // enough effective cycles to be trusted. The cycles it would need: the
    // cut, and the window grown by the squared ratio of its error to the
    // tolerance.
    const double run = static_cast<double>(cycles.size());
    const double window = static_cast<double>(cycles.size() - verdict.window_start);
    const double needed = static_cast<double>(verdict.window_start) +
                          window * verdict.precision_ratio * verdict.precision_ratio;
    if (verdict.status == Stationarity::imprecise && 4.0 * run >= static_cast<double>(max_cycles) &&
        verdict.trusted_error && needed > hopeless_factor * static_cast<double>(max_cycles))
      break;
  }
  // The last cycles, where run.max_cycles is not a multiple of
  // run.block_cycles, are judged as they stand.
  if (cycles.size() % block != 0 || cycles.size() < minimum_window_cycles)
    verdict = judge_stationarity(cycles, block, scene.run.tolerance, prescribed, grains);

  if (undamped_bed) {
    char reason[200];
    std::snprintf(reason, sizeof reason,
                  "the grains cannot dissipate (gamma_n = 0, and gamma_t or mu = 0): nothing balances the energy "
                  "they take up (the stored energy's trend %.3g +- %.2g J a cycle)",
                  verdict.stored_trend.slope, 2.0 * verdict.stored_trend.slope_sem);
    verdict.status = Stationarity::energy;
    verdict.reason = reason;
  }

  // The measurement: the cycles after the cut transient.
  const std::size_t first = verdict.window_start, n = cycles.size();
  const std::int64_t measured = static_cast<std::int64_t>(n - first);
  const DamperLedger& begin = ledgers[first];
  const DamperLedger& end = ledgers.back();
  r.stationarity = stationarity_name(verdict.status);
  r.stationarity_reason = verdict.reason;
  r.converged = verdict.stationary();
  r.cycles = static_cast<std::int64_t>(n);
  r.measured_cycles = measured;
  const MeanEstimate z = field_mean(cycles, first, &CycleRecord::z_amp);
  r.z_amp = z.mean, r.z_amp_std = z.spread, r.z_amp_sem = z.sem, r.z_amp_tau = z.tau;
  // The energies per cycle from the ledgers' totals (exact sums of the
  // cycles), their standard errors from the per-cycle series.
  const double per_cycle = 1.0 / static_cast<double>(measured);
  r.E_coll = per_cycle * ((end.grains.collision_grain + end.grains.collision_wall) -
                          (begin.grains.collision_grain + begin.grains.collision_wall));
  r.E_fric = per_cycle * ((end.grains.friction_grain + end.grains.friction_wall) -
                          (begin.grains.friction_grain + begin.grains.friction_wall));
  r.E_coll_wall = per_cycle * (end.grains.collision_wall - begin.grains.collision_wall);
  r.E_fric_wall = per_cycle * (end.grains.friction_wall - begin.grains.friction_wall);
  r.E_dashpot = per_cycle * (end.dashpot - begin.dashpot);
  r.W_base = per_cycle * (end.base_work - begin.base_work);
  r.W_grains = per_cycle * (end.grains.wall_work - begin.grains.wall_work);
  r.E_grains = r.E_coll + r.E_fric;
  r.E_coll_sem = field_mean(cycles, first, &CycleRecord::E_coll).sem;
  r.E_fric_sem = field_mean(cycles, first, &CycleRecord::E_fric).sem;
  r.E_coll_wall_sem = field_mean(cycles, first, &CycleRecord::E_coll_wall).sem;
  r.E_fric_wall_sem = field_mean(cycles, first, &CycleRecord::E_fric_wall).sem;
  r.E_dashpot_sem = field_mean(cycles, first, &CycleRecord::E_dashpot).sem;
  r.W_base_sem = field_mean(cycles, first, &CycleRecord::W_base).sem;
  r.W_grains_sem = field_mean(cycles, first, &CycleRecord::W_grains).sem;
  r.E_grains_sem = verdict.dissipation.sem;
  // What the fits tell from the noise; a fitted transient within its own
  // noise is part of the standard error's business, not a bias.
  auto told = [](const TransientEstimate& t) { return t.significant() ? t.remaining : 0.0; };
  r.z_amp_transient = prescribed ? 0.0 : told(verdict.response_transient);
  r.E_grains_transient = told(verdict.dissipation_transient);
  r.stored_change = per_cycle * (end.stored() - begin.stored());
  r.stored_change_ratio = stored_change_ratio(begin, end);
  r.stored_trend = verdict.stored_trend.slope;
  r.stored_trend_sem = verdict.stored_trend.slope_sem;
  // M* = F0 / a0 with F0 = (2/T) int F e^{-i w t} dt and, for the enclosure's
  // motion, a0 = -A w^2 (prescribed); in spring mode the enclosure's own
  // amplitude z_amp stands for A (its phase is then not zero: M_eff and
  // M_loss are reported for prescribed mode only).
  if (prescribed) {
    double cosine = 0, sine = 0;
    for (std::size_t k = first; k < n; ++k) cosine += force_cos[k], sine += force_sin[k];
    const double two_over_time = 2.0 * frequency * per_cycle;
    const double a0 = -scene.drive.amplitude * omega * omega;
    r.M_eff = two_over_time * cosine / a0;
    r.M_loss = two_over_time * sine / a0;
  } else {
    r.M_eff = r.M_loss = std::nan("");
  }
  r.ledger_residual = end.residual();
  r.ledger_residual_ratio = end.base_work != 0.0 ? r.ledger_residual / std::abs(end.base_work) : 0.0;
  r.steps = static_cast<std::int64_t>(n) * damper.steps_per_cycle();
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

PointResult run_point(const Scene& scene, double frequency, const BlockReport& report, const PointRunExtras& extras) {
  const auto started = std::chrono::steady_clock::now();
  check_point_budget(scene, frequency);
  Damper damper(scene, extras.start);
  SettleResult settled{};
  settled.bed_height = settled.bed_surface = std::nan("");  // no settling: the bed is as the state left it
  if (extras.resume && extras.start != nullptr)
    damper.resume_from(*extras.start);
  else
    settled = damper.settle();
  damper.observe_steps(extras.observer, extras.observe_every);
  PointResult r =
      measure_stationary(damper, frequency, report, extras.resume ? DriveStart::continued : DriveStart::settled);
  r.bed_height = settled.bed_height;
  r.bed_surface = settled.bed_surface;
  r.settled = settled.settled;
  if (extras.end != nullptr) *extras.end = damper.grains_state();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace pdem::damper
