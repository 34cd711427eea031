// SPDX-License-Identifier: MIT
#pragma once
// pdem's kernel: spheres between walls the caller moves, with periodic
// boundaries where asked, under the contact law of docs/physics.md, The contact law,
// integrated by velocity Verlet with an energy ledger (section 4). The kernel
// knows nothing of dampers: their box is six walls (boundaries.hpp).
//
// Usage: construct from a SystemConfig, add particles, place the walls'
// frame, then call step() repeatedly. Every refusal and every instability is
// a pdem::Error.

#if __cplusplus < 202002L
#error "pdem's C++ API needs C++20 (-std=c++20 or later; docs/abi.md); the C API, pdem/pdem.h, is plain C99"
#endif

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pdem/boundaries.hpp"
#include "pdem/compensated_sum.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/error.hpp"
#include "pdem/force_evaluation.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/ledger.hpp"
#include "pdem/threads.hpp"
#include "pdem/vec3.hpp"
#include "pdem/version.hpp"

namespace pdem {

struct ChannelWork {  // per-step works of the ledger channels on the grains, J
  double collision_grain = 0, friction_grain = 0, collision_wall = 0, friction_wall = 0;
};
struct PendingWork {  // each channel's F . v and F . a at the latest evaluation (kernel/src/step_kernels.hpp)
  ChannelWork velocity, acceleration;
};

// The pass of a step, chosen for the instruction set and the scene's
// features (defined in kernel/src/step_kernels.hpp), and the kernel's
// internal storage (kernel/src/internal: not installed).
struct KernelInput;
struct PassReport;
struct ChannelSums;
struct ParticleArrays;
class NeighborList;
using StepPass = void (*)(const KernelInput&, const NeighborList&, ParticleArrays&, ForceEvaluation&, PassReport&);

struct SystemConfig {
  // The walls (boundaries.hpp), at most max_walls; none is allowed. Default:
  // the damper's box.
  std::vector<WallPlane> walls = box_wall_list(BoxGeometry{});
  // Periodic boundaries per axis (none by default). A wall must be parallel
  // to every periodic axis, and z is periodic only without gravity, which
  // acts along -z.
  Periodicity periodic{};
  ContactParameters contact;
  double gravity = 9.81;  // m/s^2, acting along -z
  // Verlet skin as a fraction of the largest grain diameter.
  double skin_fraction = 0.1;
  // Guard: an overlap deeper than this fraction of the smaller radius stops the run.
  double max_overlap_fraction = 0.1;
  // The time step is refused if it exceeds the elastic contact time of the
  // lightest pair at this impact speed (m/s).
  double max_impact_speed = 10.0;
  // Keep the energy ledger (docs/physics.md, The energy ledger); off, a step does no bookkeeping.
  bool ledger = true;
  // Use the force kernel specialised to the contact law (no damping term when
  // gamma_n = 0, no tangential force or rotation when gamma_t or mu is 0);
  // false: the general kernel, which computes every term (the reference).
  bool specialize = true;
  // The force kernel's vector instructions; automatic picks the widest the
  // processor has (cpuid). The scalar kernel is the reference.
  InstructionSet instruction_set = InstructionSet::automatic;
  // OpenMP threads over grains for large systems (used from 4096 grains on,
  // by the vector kernels; the scalar kernel is serial), 0 to 256; 0: one per
  // processor. Results depend on the thread count, never on scheduling. Where
  // the system cannot start that many (a memory or thread limit), the team is
  // as large as it allows (threads.hpp; System::threads() tells).
  int threads = 1;
};

struct ParticleState {
  Vec3<double> position{0.0, 0.0, 0.0};
  Vec3<double> velocity{0.0, 0.0, 0.0};
  Vec3<double> angular_velocity{0.0, 0.0, 0.0};
  double radius = 0.003;
  double mass = 9.08e-4;
  double inertia = 0.0;  // moment of inertia; 0 means a solid sphere, (2/5) m R^2
};

// A contact present at the latest force evaluation, as the contact law saw
// it there: the forces are those the evaluation added to `particle`'s force
// (the other grain gets their opposite), at the velocities that evaluation
// used (within a step, the predicted ones of velocity Verlet).
struct Contact {
  std::int32_t particle;  // stable id
  std::int32_t other;     // stable id of the other grain, or -1 for a wall
  std::int32_t wall;      // the wall's index in SystemConfig::walls when other == -1, else -1
  double overlap;         // a, m
  Vec3<double> normal{0.0, 0.0, 0.0};            // unit, from the other body towards `particle`
  double normal_force = 0.0;                     // F_n along `normal` (after the clamp), N
  Vec3<double> tangential_force{0.0, 0.0, 0.0};  // F_t on `particle`, N
  // The contact's dissipation rates by ledger account (docs/physics.md, The energy ledger), W:
  // collisional (F_n - F_el) da/dt and frictional -F_t . v_t.
  double collision_power = 0.0, friction_power = 0.0;
};

// Each grain's share of the dissipation rates, by ledger account: half of
// each of its grain-grain contacts' rates, all of its wall contacts'. Summed
// over the grains, each account's rate of dissipation, W (the onset
// impulses a step adds to contacts younger than two steps, which the
// ledger books, are not rates and are left out).
struct GrainDissipation {
  double collision_grain = 0.0, friction_grain = 0.0, collision_wall = 0.0, friction_wall = 0.0;
};

class System {
 public:
  // A copy is a whole, independent system (its grains, lists and ledger).
  explicit System(const SystemConfig& config);

  // Adds a grain; returns its stable id (0, 1, 2, ... in order of addition).
  std::int32_t add_particle(const ParticleState& state);
  // Adds grains, all or none: each is checked first, and the room for all
  // made before any is added. Returns the first one's id (the others follow).
  std::int32_t add_particles(std::span<const ParticleState> states);
  // Makes room for `count` grains in all, so that adding them allocates once
  // (the arrays otherwise grow geometrically and may keep up to twice the room).
  void reserve(std::size_t count);
  std::size_t size() const;
  ParticleState particle(std::int32_t id) const;
  // Replaces a grain's state. Energy put in or taken out this way is outside the
  // ledger: call reset_ledger() afterwards when the ledger must close.
  void set_particle(std::int32_t id, const ParticleState& state);

  // Every grain's state at once, in id order, O(N), for a host that keeps
  // its own arrays (state_arrays.cpp). A vector quantity is N x 3, row-major
  // (grain k's x, y, z at 3k, 3k + 1, 3k + 2: what an
  // Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>
  // or a NumPy (N, 3) array holds), a scalar one N long; a span of another
  // length is refused. A setter checks every value before it writes any, so
  // a refused call changes nothing; like set_particle, it is outside the
  // ledger. set_positions keeps the neighbour list while every grain stays
  // within half the skin of where the list was built (after a common
  // translation), as a step does; set_radii rebuilds it.
  void get_positions(std::span<double> xyz) const;
  void get_velocities(std::span<double> xyz) const;
  void get_angular_velocities(std::span<double> xyz) const;
  void get_radii(std::span<double> radii) const;
  void get_masses(std::span<double> masses) const;
  void get_inertias(std::span<double> inertias) const;
  void set_positions(std::span<const double> xyz);
  void set_velocities(std::span<const double> xyz);
  void set_angular_velocities(std::span<const double> xyz);
  // Radii alone: the masses and inertias stay (set_masses after, to make
  // them a solid sphere's again).
  void set_radii(std::span<const double> radii);
  // Inertias empty (or an entry 0): solid spheres, (2/5) m R^2 at the current radii.
  void set_masses(std::span<const double> masses, std::span<const double> inertias = {});
  // The contact forces and torques of the latest evaluation, N x 3 in id
  // order: after a step, the step's (at velocity Verlet's predicted
  // velocities, as contacts() reports them); after the state was set, at
  // that state, evaluated now.
  void get_forces(std::span<double> xyz);
  void get_torques(std::span<double> xyz);
  // Each grain's GrainDissipation at the latest force evaluation, in id order.
  void get_dissipation_rates(std::span<GrainDissipation> rates);
  // Evaluates the forces at the current state, without stepping, where the
  // state changed since the latest evaluation: for a host that integrates
  // the grains itself and asks pdem for forces only.
  void evaluate_forces() { refresh_forces(); }

  // The walls' frame now (boundaries.hpp): its translation and velocity.
  void set_wall_frame(const WallFrame& frame);
  const WallFrame& wall_frame() const { return frame_; }
  // The frame's z translation and velocity alone, for a box shaken along z:
  // the height of the floor of box_walls(), whose ceiling is at floor + height.
  void set_floor(double height, double velocity);
  double floor_height() const { return frame_.displacement.z; }
  double floor_velocity() const { return frame_.velocity.z; }

  // One velocity-Verlet step of length dt, at whose end the walls' frame is
  // frame_end (each wall moves by its own velocity besides).
  void step(double dt, const WallFrame& frame_end);
  // The frame's z at the end of the step floor_height_end, moving at
  // floor_velocity_end (x and y continue at their velocities).
  void step(double dt, double floor_height_end, double floor_velocity_end);
  // One step with the frame continuing at its current velocity.
  void step(double dt) { step(dt, WallFrame{frame_.displacement + dt * frame_.velocity, frame_.velocity}); }

  // The elastic contact time of the lightest pair at the configured maximum
  // impact speed: the largest time step step() accepts.
  double max_time_step() const;

  // The ledger now. The baseline is the state at the first step, or at the
  // last reset_ledger(). With config.ledger off, only the stored energies are
  // filled in (the transfers stay zero, so the residual means nothing).
  EnergyLedger ledger();
  void reset_ledger();

  // What the grains exert on each wall at the latest force evaluation, in
  // the order of SystemConfig::walls.
  std::span<const WallLoad> wall_loads() {
    refresh_forces();
    return {latest_.wall_loads.data(), static_cast<std::size_t>(latest_.wall_count)};
  }
  // Contacts present at the latest force evaluation, found through the
  // neighbour list: each pair once, with its forces and dissipation rates.
  std::vector<Contact> contacts();
  // The same into `found`, whose room is reused: a host that asks every
  // step then allocates nothing (a fresh vector of a large bed's contacts
  // costs more in page faults than finding them).
  void contacts(std::vector<Contact>& found);
  // Contact force and torque on a grain at the latest force evaluation.
  Vec3<double> contact_force(std::int32_t id);
  Vec3<double> contact_torque(std::int32_t id);

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  std::size_t neighbor_list_builds() const;
  // Wall-clock seconds spent in those builds (for pdem bench's breakdown).
  double neighbor_list_build_seconds() const { return list_build_seconds_; }
  std::size_t neighbor_list_entries() const;
  // Entries as stored for the vector kernel, with each group's padding (>= neighbor_list_entries()).
  std::size_t neighbor_list_stored_entries() const;
  // The contact law's evaluations and contacts over every force evaluation
  // since construction (force_evaluation.hpp); with instruction_set_lanes(),
  // the share of the vector kernel's lanes that held a contact.
  const ContactLawCounts& contact_law_counts() const { return law_counts_; }
  // Heap memory of the particle arrays and the neighbour list, bytes.
  std::size_t memory_bytes() const;
  // As constructed, with each wall's normal normalised.
  const SystemConfig& config() const { return config_; }
  // The instruction set the force kernel runs with (never automatic).
  InstructionSet instruction_set() const { return instruction_set_; }
  // The kernel's threads: config().threads (0: one per processor), fewer
  // once a step found the system could not start that many.
  int threads() const { return threads_; }

 private:
  std::int32_t slot_of(std::int32_t id) const;
  // add_particle after its checks (add_particles checks all grains first).
  std::int32_t append_particle(const ParticleState& state);
  void write_particle(std::size_t slot, const ParticleState& state);
  void advance(double dt, const WallFrame& frame_end);  // step() without its guard
  void place_walls();  // the walls the passes see, at the current time and frame
  void update_limits();  // after a grain changed: skin, time-step check, lists and forces
  void refresh_forces();  // evaluates forces at the current state if anything changed since
  void rebuild_neighbors();
  void touching_pairs(std::vector<Contact>& found) const;  // contacts() at forces already current
  // The contact law's view of a contact, filling in `contact`'s forces and
  // powers (slots i and j; j < 0: wall -1 - j), at the velocities the latest evaluation used.
  void describe_contact(std::size_t i, std::int32_t j, Contact& contact) const;
  void check_length(const char* what, std::size_t length, std::size_t per_grain) const;
  void update_extremes();  // max_radius_ and min_mass_ from every grain
  // The pass at the current floor: drift by dt (or not), forces, kick (or not).
  void run_pass(double dt, bool drift, bool kick, PassReport& report);
  struct DriftBound {
    double largest_squared;  // max |d_i - shift|^2 (NaN for a non-finite state)
    Vec3<double> shift;
  };
  DriftBound drift_bound(double dt, bool from_build) const;
  DriftBound displacement_bound_since_build() const;  // drift_bound(0, true), vectorised
  bool holds_for_skin(double displacement_squared) const;
  bool list_holds_after_drift(double dt);
  void book_transfers(double dt, const ChannelSums& sums, const ForceEvaluation& start,
                      const Vec3<double>& frame_start);
  void check_inside_walls();
  Vec3<double> separation(std::int32_t i, std::int32_t j) const;  // r_i - r_j at the minimum image
  // Grain slot i's deepest overlap, as a fraction of the smaller radius, and
  // its partner: a neighbour's slot, or -1 - wall index (for the overlap guard's message).
  struct DeepestOverlap {
    std::int32_t partner;
    double fraction;
  };
  DeepestOverlap deepest_overlap(std::int32_t slot) const;
  [[noreturn]] void report_outside(std::int64_t slot);
  [[noreturn]] void report_deep_overlap(std::int32_t slot, const char* cause,
                                        ErrorKind kind = ErrorKind::unstable);
  void check_time_step(double dt);
  // Marks the system failed (it cannot be stepped again) and throws.
  [[noreturn]] void fail(const std::string& message, ErrorKind kind = ErrorKind::unstable);

  SystemConfig config_;
  InstructionSet instruction_set_;
  int threads_ = 1;
  bool team_checked_ = false;  // threads_ known to start (startable_threads), once the grains need them
  StepPass pass_;
  // The grains' arrays, the neighbour list and the walls and periods as the
  // passes see them (kernel/src/system_storage.hpp).
  struct Storage;
  // Owns the Storage, and copies it with the system.
  class StoragePointer {
   public:
    StoragePointer();
    StoragePointer(const StoragePointer& other);
    StoragePointer& operator=(const StoragePointer& other);
    StoragePointer(StoragePointer&&) noexcept;
    StoragePointer& operator=(StoragePointer&&) noexcept;
    ~StoragePointer();
    Storage* operator->() const { return storage_.get(); }

   private:
    std::unique_ptr<Storage> storage_;
  };
  StoragePointer storage_;
  std::vector<std::int32_t> slot_of_id_;
  double max_radius_ = 0.0;
  double min_mass_ = 0.0;
  double skin_ = 0.0;
  // The list criterion for the next drift (step_kernels.hpp): its common
  // translation, max |d_i - shift|^2, and the step it was computed for.
  Vec3<double> drift_shift_{0.0, 0.0, 0.0};
  double next_displacement_squared_ = std::numeric_limits<double>::infinity();
  double predicted_dt_ = std::numeric_limits<double>::quiet_NaN();

  WallFrame frame_;
  double time_ = 0.0;
  double list_build_seconds_ = 0.0;
  std::int64_t steps_ = 0;
  double accepted_dt_ = std::numeric_limits<double>::quiet_NaN();  // the last time step check_time_step passed
  bool forces_current_ = false;
  // The latest evaluation was a step's, whose forces saw the predicted
  // velocities (since kept in ParticleArrays' kicked arrays), not the current ones.
  bool forces_saw_predicted_velocities_ = false;
  bool neighbors_current_ = false;
  // Every grain was found in front of the walls as they are now (a setter
  // checked it), so the next evaluation need not look again; cleared
  // whenever the walls are placed.
  bool walls_checked_ = false;
  bool failed_ = false;
  std::string failure_;
  ErrorKind failure_kind_ = ErrorKind::unstable;  // what the failure was, for the calls that refuse after it

  ForceEvaluation latest_;  // results of the latest force evaluation
  std::vector<Contact> rate_contacts_;  // get_dissipation_rates' scratch, its room kept between calls
  ContactLawCounts law_counts_;  // summed over every evaluation

  PendingWork pending_;  // the latest forces' half of the next step's channel works
  // Ledger accumulators (docs/physics.md, The energy ledger), compensated.
  CompensatedSum collision_grain_, collision_wall_, friction_grain_, friction_wall_, wall_work_;
  double baseline_stored_ = 0.0;
  bool baseline_pending_ = true;
};

}  // namespace pdem
