// SPDX-License-Identifier: MIT
#pragma once
// The particle damper (docs/physics.md, The device): the kernel's grains in
// an enclosure of mass M on a spring K and dashpot C whose other end, the
// base, moves as z_b = A cos(w t); or, in "prescribed" mode, an enclosure that
// itself follows z = A cos(w t) (a shaker table). The enclosure is integrated
// with the grains in the same velocity-Verlet step and the same ledger.

#include <cstdint>
#include <functional>

#include "pdem/compensated_sum.hpp"
#include "pdem/system.hpp"
#include "scene.hpp"
#include "state_file.hpp"

namespace pdem::damper {

// The whole device's energy ledger, J (docs/physics.md, The energy ledger).
struct DamperLedger {
  EnergyLedger grains;                 // the kernel's part
  double enclosure_kinetic = 0.0;      // 1/2 M z'^2
  double enclosure_gravitational = 0.0;  // M g z
  double spring = 0.0;                 // 1/2 K (z - z_b)^2
  double base_work = 0.0;              // W_base; in prescribed mode, the work the enclosure does on the grains
  double dashpot = 0.0;                // D_dashpot
  double baseline_stored = 0.0;

  double stored() const { return grains.stored() + enclosure_kinetic + enclosure_gravitational + spring; }
  double residual() const { return (stored() - baseline_stored) - (base_work - dashpot - grains.dissipated()); }
};

struct SettleResult {
  bool settled;            // the kinetic-energy criterion was met within run.settle_max_time
  double time;             // s of settling
  double kinetic_per_grain;  // J, at the end
  double bed_height;       // m above the floor: the highest grain top
  // m above the floor: twice the grains' mean centre height, the height of a
  // bed of uniform density with the same centre of mass (the zero-restitution
  // model's h_bed; the highest grain top stands above the bed's surface).
  double bed_surface;
};

// Refuses up front, with a SceneError naming the keys, a point at this
// drive frequency whose time step would not resolve the drive (a run.dt
// coarser than 1/200 of its period) or the enclosure's own motion on its
// spring and dashpot, or whose steps, counted at their limits
// (run.settle_max_time, run.max_cycles), would exceed run.max_steps.
void check_point_budget(const Scene& scene, double frequency);
// The same for settling alone (the zero-restitution model's bed).
void check_settle_budget(const Scene& scene);

// A lumped start: the enclosure's floor height and velocity, and the bed
// lifted as one block by `lift` above the floor with velocity
// `bed_velocity` (the zero-restitution model's state at a cycle's start).
struct LumpedStart {
  double z, v;          // m, m/s
  double lift;          // m, >= 0
  double bed_velocity;  // m/s
};

// The settled bed's geometry above the floor (SettleResult's bed_height and bed_surface).
struct BedGeometry {
  double height;   // m, the highest grain top
  double surface;  // m, twice the mean grain-centre height
};

class Damper {
 public:
  // Builds the system and inserts the grains without overlap on a jittered
  // lattice from the scene's seed (deterministic). Throws SceneError if they
  // do not fit.
  // With `start`, the grains are those of a state file instead (as many as
  // grains.count, moved with the floor to where this damper's floor is).
  explicit Damper(const Scene& scene, const GrainsState* start = nullptr);

  // Lets the grains settle under gravity with the enclosure held at its
  // static equilibrium (spring mode) or at z = A (prescribed mode), until the
  // kinetic energy per grain is below run.settle_energy.
  SettleResult settle();

  // Starts the drive at the given frequency: t = 0, the enclosure with the
  // bed on the linear steady state of M + m_p, passing its static
  // equilibrium (spring mode: the base then moves as A cos(w t + phi)), or
  // the enclosure at +A and at rest (prescribed mode); the ledger's baseline
  // is taken here. The time step is set so that a drive period is a whole
  // number of steps.
  void start_drive(double frequency);
  // Spring mode: starts the drive at the given frequency with the base at +A
  // (phase 0) from a lumped state instead; the lift is capped so that the
  // bed's top stays a tenth of a grain below the ceiling.
  void start_drive(double frequency, const LumpedStart& lumped);
  // Changes the drive to another frequency where the last one left the
  // damper, after a whole number of its cycles (a continued sweep): the
  // grains and the enclosure keep their state, the drive its phase, so that
  // the base (spring mode) or the enclosure (prescribed mode: at +A and at
  // rest, where every cycle ends) moves on without a jump in position; t = 0
  // and the ledger's baseline are taken again.
  void continue_drive(double frequency);
  // Puts the enclosure and the grains back where a driven state was taken
  // (the floor's height and velocity, the drive's frequency and phase; the
  // grains at their heights above that floor), so that continue_drive goes
  // on from it without settling again (pdem run --continue). The damper
  // must have been built from that state. Throws SceneError for a state
  // that was not taken while driven.
  void resume_from(const GrainsState& state);
  void step();
  // Calls observer(*this) after every `every`-th drive step from now (0:
  // every steps_per_cycle / 20 steps, about 20 times a drive cycle), for
  // trajectory frames; an empty observer stops the calls.
  void observe_steps(std::function<void(Damper&)> observer, std::int64_t every);

  double time() const { return static_cast<double>(drive_steps_) * dt_; }
  double dt() const { return dt_; }
  std::int64_t steps_per_cycle() const { return steps_per_cycle_; }
  double frequency() const { return frequency_; }
  double enclosure_height() const { return z_; }
  double enclosure_velocity() const { return v_; }
  double base_height() const;
  double base_velocity() const;
  // z component of the total force the walls exert on the grains, N.
  double wall_force_on_grains() const { return wall_force_on_grains_; }
  // z component of the impulse the walls gave the grains in the last step
  // beyond the trapezoid of that force: the onset impulses of contacts
  // younger than two steps (pdem::WallLoad::onset_impulse), N s.
  double wall_onset_impulse_on_grains() const { return wall_onset_impulse_on_grains_; }
  DamperLedger ledger();
  System& grains() { return system_; }
  const Scene& scene() const { return scene_; }
  double grain_mass_total() const;
  BedGeometry bed_geometry();
  // The grains now, in id order, with the floor, the drive's time and, once
  // driven, its frequency and phase.
  GrainsState grains_state();

 private:
  bool prescribed() const { return scene_.drive.mode == "prescribed"; }
  void drive_step();  // step() without the observer
  double static_height() const;
  void place_from(const GrainsState& start);
  void update_wall_force();
  // Gives the enclosure the velocity v and adds its change to every grain's.
  void carry_bed(double velocity);
  void set_drive_frequency(double frequency);  // omega, the step and t = 0
  void take_baseline();  // of the ledger, as a drive starts
  // Spring mode: the suspension's force, the relative velocity and the
  // enclosure's acceleration at the current state and drive.
  void start_suspension();

  Scene scene_;
  System system_;
  double dt_target_;
  double dt_;
  double frequency_ = 0.0, omega_ = 0.0;
  double drive_phase_ = 0.0;  // phi in z_b = A cos(w t + phi) (spring mode) or z = A cos(w t + phi) (prescribed: 0)
  std::function<void(Damper&)> observer_;  // observe_steps
  std::int64_t observe_every_ = 0;
  std::int64_t observe_start_ = 0;  // the drive step observe_steps was called at; frames count from there
  std::int64_t steps_per_cycle_ = 0;
  std::int64_t drive_steps_ = 0;
  double z_ = 0.0, v_ = 0.0, a_ = 0.0;  // enclosure floor height, velocity, acceleration
  double wall_force_on_grains_ = 0.0;
  double wall_onset_impulse_on_grains_ = 0.0;
  // Spring plus dashpot force magnitude f = K (z - z_b) + C (v - v_b) and the
  // dashpot's relative velocity at the latest evaluation (force on the enclosure is -f).
  double suspension_force_ = 0.0, relative_velocity_ = 0.0;
  CompensatedSum base_work_, dashpot_;
  double baseline_stored_ = 0.0;
};

}  // namespace pdem::damper
