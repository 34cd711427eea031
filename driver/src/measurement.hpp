// SPDX-License-Identifier: MIT
#pragma once
// The stationary-state measurement of docs/physics.md, What is measured at one drive
// frequency: per-cycle amplitude and energies. After every run.block_cycles
// cycles the test of docs/stationarity.md (stationarity.hpp) cuts the
// transient and judges the rest. The run stops once the point is
// stationary and its means are known to run.tolerance; once it is
// stationary but so irregular that run.max_cycles would not make it so
// ("imprecise", its error bars measured); or at run.max_cycles (converged
// = false where it is not stationary, and `stationarity` says which test
// failed).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "damper.hpp"
#include "state_file.hpp"
#include "stationarity.hpp"

namespace pdem::damper {

struct PointResult {
  double f = 0;           // Hz
  double z_amp = 0;       // m, mean per-cycle half range of the enclosure over the measured cycles
  double z_amp_std = 0;   // m, spread (standard deviation) of the per-cycle amplitude
  std::int64_t cycles = 0;  // cycles run in all (transient and measured)
  std::int64_t measured_cycles = 0;
  bool converged = false;  // stationary: stationarity is "stationary" or "imprecise"
  std::string stationarity = "short";  // stationarity_name of the test's verdict
  std::string stationarity_reason;     // what failed, with its numbers; empty when converged
  // How the drive started: "zero-restitution" (run.start), "linear" (the
  // linear steady state of M + m_p, or prescribed mode's +A at rest) or
  // "continued" (where the previous frequency left the damper).
  std::string start = "linear";
  // Per cycle over the measured cycles, J. E_coll and E_fric are the totals
  // (grain-grain plus grain-wall); E_coll_wall and E_fric_wall their wall parts.
  double E_coll = 0, E_fric = 0, E_coll_wall = 0, E_fric_wall = 0, E_dashpot = 0, W_base = 0;
  double W_grains = 0;  // work the enclosure's walls do on the grains, per cycle
  double E_grains = 0;  // E_coll + E_fric
  // The standard errors of those means, corrected for the correlation
  // between cycles (stationarity.hpp, estimate_mean): mean +- 2 sem covers
  // the stationary value in about 95 % of cases.
  double z_amp_sem = 0, E_coll_sem = 0, E_fric_sem = 0, E_coll_wall_sem = 0, E_fric_wall_sem = 0, E_dashpot_sem = 0,
         W_base_sem = 0, W_grains_sem = 0, E_grains_sem = 0;
  double z_amp_tau = 1;  // cycles, the integrated autocorrelation time of the per-cycle amplitude
  // The fitted transient still held in the means of z_amp (m) and E_grains
  // (J per cycle), signed; 0 where the fit does not tell it from the noise.
  double z_amp_transient = 0, E_grains_transient = 0;
  double stored_change = 0;  // change of stored energy per cycle over the measured cycles
  double stored_change_ratio = 0;  // |stored change| / |work put in| over the measured cycles
  // The stored energy's slope over the measured cycles and its standard error, J per cycle.
  double stored_trend = 0, stored_trend_sem = 0;
  std::vector<CycleRecord> per_cycle;  // every cycle run, transient included (pdem run's cycles.csv)
  // The grains' complex effective mass F/a at the drive frequency (F: the
  // walls' force on the grains, a: the enclosure's acceleration): in-phase
  // part and loss part (>= 0 when the grains absorb energy), kg.
  double M_eff = 0, M_loss = 0;
  double ledger_residual = 0;  // J, the whole driven run
  // ledger_residual over the energy put in over the same run (|W_base| in all): the ledger's closure, relative.
  double ledger_residual_ratio = 0;
  std::int64_t steps = 0;      // driven steps
  double dt = 0;
  double wall_s = 0;
  // Beside the DEM: the analytic empty enclosure (mass M) and the same with M + m_p.
  double z_amp_empty = 0, z_amp_mass_corrected = 0;
  double bed_height = 0;   // m, the settled bed's highest grain top above the floor
  double bed_surface = 0;  // m, twice its mean grain-centre height (the zero-restitution model's h_bed)
  bool settled = false;
};

// Called after each judged block with the cycles so far and the test's verdict.
using BlockReport = std::function<void(std::int64_t, const StationarityVerdict&)>;

// How a point's drive starts: on the settled bed (Damper::start_drive, from
// the state run.start names), or where the previous frequency's run left
// the damper (Damper::continue_drive).
enum class DriveStart { settled, continued };

// Runs the drive on an already settled damper until stationary and measures.
PointResult measure_stationary(Damper& damper, double frequency, const BlockReport& report = {},
                               DriveStart start = DriveStart::settled);

// Measures one point on a copy of a settled damper (sweeps and resonance
// searches settle a case once), with the settling's bed height and flag.
PointResult measure_from_settled(const Damper& settled, const SettleResult& settle, double frequency);

// What a single run (pdem run) may add to a point: where it starts, where its
// state goes at the end, and an observer of its drive steps.
struct PointRunExtras {
  const GrainsState* start = nullptr;     // --state: these grains instead of the scene's lattice
  bool resume = false;                    // --continue: go on from start's drive without settling (Damper::resume_from)
  GrainsState* end = nullptr;             // --write-state: the grains at the end
  std::function<void(Damper&)> observer;  // --dump: called after every observe_every-th drive step
  std::int64_t observe_every = 0;
};

// Builds, settles and measures one point of a scene: from the scene's own
// lattice, or as `extras` says.
PointResult run_point(const Scene& scene, double frequency, const BlockReport& report = {},
                      const PointRunExtras& extras = {});

}  // namespace pdem::damper
