// SPDX-License-Identifier: MIT
#pragma once
// Scene files (TOML, DESIGN.md "Scene keys") and their command-line overrides.
// Defaults are the paper's optimum device (scenes/paper-optimum.toml). Every
// key is checked for type and range; an error names the key and the range.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pdem/contact_law.hpp"
#include "pdem/system.hpp"

namespace pdem::damper {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Scene {
  struct Grains {
    std::int64_t count = 250;
    double diameter = 0.006;  // m; with total_mass, the reference for the density and k_n
    double mass = 9.08e-4;    // kg per grain (or set density)
    double density = 0.0;     // kg/m^3; 0 means "derived from mass"
    // kg shared equally by the grains, whose diameter then follows from the
    // density (paper Fig. 4: N varies at constant m_p); 0 means "unset". It
    // wins over mass, which with diameter then only gives the density.
    double total_mass = 0.0;
    std::int64_t seed = 1;
  } grains;
  struct Contact {
    double kn = 4.02e9;   // N m^-3/2 (or set young and poisson)
    double young = 0.0;   // Pa; 0 means "kn given directly"
    double poisson = 0.28;
    // "hertz": k_n follows the grain diameter d as sqrt(d / grains.diameter)
    // (Hertz); "fixed": k_n stays its value at grains.diameter.
    std::string kn_scaling = "hertz";
    double gamma_n = 3660.0;
    double gamma_t = 10980.0;
    double mu = 0.3;
    bool clamp = true;
    bool onset_correction = true;
    TorqueArm torque_arm = TorqueArm::radius;
  } contact;
  struct Enclosure {
    double mass = 2.37;        // kg
    double side = 0.03675;     // m
    double height = 0.12255;   // m
    double spring = 21500.0;   // N/m
    double dashpot = 7.6;      // N s/m
  } enclosure;
  struct Drive {
    std::string mode = "spring";  // "spring" or "prescribed"
    double amplitude = 0.0045;    // m
    double frequency = 15.0;      // Hz
  } drive;
  struct World {
    double gravity = 9.81;  // m/s^2 along -z
  } world;
  struct Run {
    double dt = 0.0;  // s; 0 means "auto"
    // With run.dt "auto": the largest error the time step may make in a
    // head-on collision at 1 m/s (restitution, and the energy balance as a
    // fraction of its energy, over impact phases); the step follows from it
    // (collision.hpp, accuracy_time_step). 0: the fixed t_c / 25.
    double accuracy = 0.0;
    double settle_energy = 1e-7;  // J per grain: settling ends below this kinetic energy
    double settle_max_time = 2.0;  // s
    double tolerance = 0.01;       // relative accuracy of z_amp and of the grains' dissipation per cycle
    std::int64_t block_cycles = 5;
    std::int64_t max_cycles = 400;
    // Time steps one point may take at most (settling, transient and
    // measurement, counted at their limits): refused up front beyond it.
    std::int64_t max_steps = 2000000000;
    // s of wall-clock time the command may take, counted from its start and
    // checked as it runs (wall_clock.hpp); 0: no limit.
    double max_wall_time = 0.0;
    bool ledger = true;
    // Sweep points in parallel; for `pdem run` and `pdem trace`, the one
    // point's kernel threads (which it uses from 4096 grains on). 0: all cores.
    std::int64_t threads = 0;
    // Not a key: the kernel threads of one point, set by the command from
    // threads (a sweep's points run single-threaded, side by side).
    int kernel_threads = 1;
    std::string instruction_set = "automatic";  // force kernel: automatic, scalar, avx2, avx512
    // How a point's drive starts in spring mode with grains: on the
    // zero-restitution model's stationary state ("zero-restitution") or on
    // the linear steady state of M + m_p ("linear").
    std::string start = "linear";
  } run;

  // The grains as they are simulated. Users derive them here at use time,
  // never from grains.* directly, so that overrides in any order (grains.count
  // after grains.total_mass) give the same grains.
  //
  // The grain's mass: total_mass / count when total_mass is set and there
  // are grains; else mass, or density times the volume at grains.diameter.
  double grain_mass() const;
  // grains.density, or the density that grains.mass and grains.diameter imply
  // (8028 kg/m^3 for the paper's grains).
  double grain_density() const;
  // grains.diameter, or with total_mass the diameter of a sphere of
  // grain_mass() at grain_density().
  double grain_diameter() const;
  // k_n at grain_diameter() (docs/physics.md, The device): contact.kn times
  // sqrt(d / grains.diameter), or from young and poisson E sqrt(d / 2) /
  // (3 (1 - nu^2)); with kn_scaling "fixed", d = grains.diameter.
  double hertz_stiffness() const;
  // hertz_stiffness()'s rule with the scene's numbers, for the outputs' meta,
  // e.g. "hertz: k_n = 4.02e+09 * sqrt(d / 0.006)".
  std::string stiffness_rule() const;
  // The kernel's configuration: the enclosure as the box, the contact law,
  // gravity, ledger and instruction set.
  SystemConfig system_config() const;
};

// Reads a scene file over the defaults; throws SceneError.
Scene load_scene(const std::string& path);
// Applies one "section.key=value" override; throws SceneError.
void apply_override(Scene& scene, const std::string& assignment);
// All keys with their allowed values, for --help and error messages.
std::vector<std::string> scene_keys();
// A key's unit, docs/scene.md's in short ASCII form ("J/grain", "cycles";
// "-" for a pure number, a count, a flag or a choice); throws SceneError for
// an unknown key.
std::string scene_key_unit(const std::string& key);

// load_scene's rules on scene text in memory; source_name stands for the
// file's path in the messages. Throws SceneError.
Scene parse_scene(std::string_view text, const std::string& source_name);

}  // namespace pdem::damper
