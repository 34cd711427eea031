// SPDX-License-Identifier: MIT
// The `pdem` executable: subcommands of DESIGN.md "Driver and CLI".
// Exit codes: 0 success, 1 a run failed (instability), 2 bad input.

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "collision.hpp"
#include "commands.hpp"
#include "output_folder.hpp"
#include "pdem/error.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem_commit.hpp"  // PDEM_COMMIT, generated at build time
#include "scene.hpp"
#include "scene_files.hpp"

namespace {

using pdem::damper::Scene;

constexpr int exit_bad_input = 2;
constexpr int exit_run_failed = 1;

// A number option's check. CLI::Range lets NaN through (every comparison with
// NaN is false), so each number is required finite and in its range here.
CLI::Validator finite_in(double low, double high, bool low_open = false, bool high_open = false) {
  std::ostringstream range;
  range << (low_open ? "(" : "[") << low << ", " << high << (high_open ? ")" : "]");
  return CLI::Validator(
      [=, text = range.str()](std::string& input) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(input, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        // An empty string converts nothing, so used == size() alone would pass it as 0.
        const bool ok = !input.empty() && used == input.size() && std::isfinite(v) &&
                        (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
        return ok ? std::string() : "must be a number in " + text + " (got '" + input.substr(0, 64) + "')";
      },
      "NUMBER in " + range.str());
}

// A path or K/N option given as "" would otherwise mean "not given".
const CLI::Validator not_empty(
    [](std::string& input) { return input.empty() ? std::string("must not be empty") : std::string(); }, "NOT EMPTY");

// A scene: a file, or the name of an installed one (scene_files.hpp), replaced by its path.
const CLI::Validator scene_file(
    [](std::string& input) {
      try {
        input = pdem::damper::find_scene(input, pdem::damper::executable_scene_folders());
        return std::string();
      } catch (const pdem::damper::SceneError& e) {
        return std::string(e.what());
      }
    },
    "SCENE");

// CLI11 reads "-1" into an unsigned index as 2^64 - 1.
const CLI::Validator whole_number(
    [](std::string& input) {
      // No leading zero: CLI11 reads 010 as octal (8).
      const bool ok = !input.empty() && input.size() <= 18 &&
                      input.find_first_not_of("0123456789") == std::string::npos && (input[0] != '0' || input == "0");
      return ok ? std::string() : "must be a whole number from 0 (got '" + input.substr(0, 64) + "')";
    },
    "INDEX");

Scene scene_with_overrides(const std::string& path, const std::vector<std::string>& overrides) {
  Scene scene = path.empty() ? Scene{} : pdem::damper::load_scene(path);
  for (const auto& o : overrides) pdem::damper::apply_override(scene, o);
  return scene;
}

void print_collision(const pdem::damper::CollisionSetup& s, const pdem::damper::CollisionResult& r) {
  std::printf("%s collision, v_n = %g m/s, v_t = %g m/s, w1 = %g rad/s", s.wall ? "sphere-wall" : "sphere-sphere",
              s.normal_speed, s.tangential_speed, s.spin_1);
  if (!s.wall) std::printf(", w2 = %g rad/s", s.spin_2);  // %g as w1: not std::to_string's 0.000000
  std::printf("\n");
  std::printf("  normal restitution e_n      %.8f\n", r.e_n);
  if (std::isfinite(r.e_t))
    std::printf("  tangential restitution e_t  %.8f   (contact point v_t: %.6g -> %.6g m/s)\n", r.e_t, r.vt_in, r.vt_out);
  std::printf("  outgoing spin w_out         %.8g rad/s\n", r.w_out);
  if (std::isfinite(r.w2_out)) std::printf("  outgoing spin w2_out        %.8g rad/s\n", r.w2_out);
  std::printf("  contact time                %.8g s\n", r.t_contact);
  std::printf("  maximum overlap             %.8g m\n", r.a_max);
  std::printf("  dissipated: collisional     %.8g J\n", r.E_coll);
  std::printf("              frictional      %.8g J   (of %.8g J kinetic energy in)\n", r.E_fric, r.E_in);
  std::printf("  ledger residual             %.3g J\n", r.ledger_residual);
  std::printf("  %lld steps of dt = %.6g s\n", static_cast<long long>(r.steps), r.dt);
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit a write raises SIGXFSZ, and into a closed pipe
  // SIGPIPE, either of which would end pdem by a signal; ignored, the write
  // fails with EFBIG or EPIPE and the command reports it (exit 1).
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGPIPE, SIG_IGN);
  pdem::damper::remove_created_folders_on_signals();
  CLI::App app{"pdem: discrete element simulation of particle dampers"};
  app.set_version_flag("--version", std::string("pdem " PDEM_VERSION " (commit " PDEM_COMMIT "); force kernel: ") +
                                        pdem::instruction_set_name(pdem::detect_instruction_set()) +
                                        " (the widest of scalar, avx2, avx512 this processor supports)");
  app.require_subcommand(1);

  // pdem collide
  auto* collide = app.add_subcommand("collide", "One two-body collision without gravity (sphere-sphere or sphere-wall)");
  pdem::damper::CollisionSetup setup;
  double angle = std::nan("");
  std::string collide_scene;
  std::vector<std::string> collide_sets;
  bool collide_json = false;
  collide->add_flag("--wall", setup.wall, "a sphere on the fixed floor instead of two spheres");
  collide->add_option("--v0", setup.normal_speed, "normal approach speed, m/s; with --angle, the impact speed")
      ->required()
      ->check(finite_in(0.0, 1000.0, true));
  auto* vt_option = collide->add_option("--vt", setup.tangential_speed, "tangential relative velocity of the centres, m/s")
                        ->check(finite_in(-1000.0, 1000.0));
  collide->add_option("--angle", angle, "impact angle from the normal, degrees: v_n = v0 cos, v_t = v0 sin")
      ->excludes(vt_option)
      ->check(finite_in(0.0, 90.0, false, true));
  collide->add_option("--w1", setup.spin_1, "spin of sphere 1 about y, rad/s")->check(finite_in(-1e6, 1e6));
  collide->add_option("--w2", setup.spin_2, "spin of sphere 2 about y, rad/s")->check(finite_in(-1e6, 1e6));
  collide->add_option("--steps-per-contact", setup.steps_per_contact,
                      "time steps per elastic contact time when run.dt is auto")
      ->check(finite_in(10.0, 1e5));
  collide->add_option("--scene", collide_scene, "scene file or name for the contact parameters (default: the paper's)")
      ->transform(scene_file);
  collide->add_option("--set", collide_sets, "override a scene key, section.key=value");
  collide->add_flag("--json", collide_json, "print the result as one JSON document");

  // pdem run / sweep / trace / model
  using pdem::damper::CommonOptions;
  auto add_common = [](CLI::App* command, CommonOptions& o, bool scene_positional) {
    if (scene_positional)
      command->add_option("SCENE", o.scene_path, "scene file (TOML), or an installed scene's name")
          ->required()
          ->transform(scene_file);
    else
      command->add_option("--scene", o.scene_path, "scene file (TOML) or name; default: the paper's optimum")
          ->transform(scene_file);
    command->add_option("--set", o.overrides, "override a scene key, section.key=value");
    command->add_option("--out", o.out, "output folder (created); nothing is written on error")->check(not_empty);
    command->add_flag("--json", o.json, "print the result as one JSON document on stdout");
  };
  CommonOptions run_options, sweep_options, trace_options, model_options;
  double run_frequency = std::nan(""), trace_frequency = 0.0;
  std::string model_frequencies, model_name;
  pdem::damper::SweepOptions sweep_request;
  int threads = 0, trace_cycles = 3;

  auto* run = app.add_subcommand("run", "One drive frequency, run to its stationary state");
  add_common(run, run_options, true);
  run->add_option("--f", run_frequency, "drive frequency, Hz (default: the scene's drive.frequency)")
      ->check(finite_in(0.0, 10000.0, true));
  pdem::damper::StateFiles run_state;
  run->add_option("--state", run_state.start,
                  "start from the grains of this extended XYZ file (as --write-state writes it) instead of the "
                  "scene's lattice")
      ->check(CLI::ExistingFile);
  run->add_option("--write-state", run_state.end,
                  "write the grains at the end (positions, velocities, spins, radii, masses) to this extended XYZ "
                  "file, which OVITO and ASE read")
      ->check(not_empty);
  run->add_flag("--continue", run_state.resume,
                "with --state: go on from the state's drive (a file --write-state wrote after a run) without settling "
                "again");
  auto add_dump = [](CLI::App* command, pdem::damper::StateFiles& files) {
    command
        ->add_option("--dump", files.dump,
                     "write the grains every --every drive steps to this multi-frame extended XYZ file (OVITO, ASE)")
        ->check(not_empty);
    command->add_option("--every", files.every, "drive steps between --dump's frames (default 0: steps per cycle / 20, about 20 frames a cycle)")
        ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000000}));
  };
  add_dump(run, run_state);

  auto* sweep =
      app.add_subcommand("sweep", "A frequency list times cases of scene keys (--grid, --zip), points in parallel");
  add_common(sweep, sweep_options, true);
  sweep->add_option("--f", sweep_request.frequencies,
                    "frequencies, a:b:step or v1,v2,... (Hz); with --resonance the search range a:b (optional)");
  sweep->add_flag("--resonance", sweep_request.resonance,
                  "a resonance search per case (f_r, z_r and the point at f_r) instead of the frequency list");
  sweep->add_option("--model", sweep_request.search.model, "with --resonance: dem (default) or zero-restitution");
  sweep->add_option("--df", sweep_request.search.tolerance, "with --resonance: frequency tolerance, Hz (default 0.02)");
  sweep->add_option("--grid-points", sweep_request.search.grid_points,
                    "with --resonance: points of the bracketing grid (default 9 for dem, 81 for zero-restitution)");
  double sweep_clearance = std::nan("");
  sweep->add_option("--clearance", sweep_clearance, "with --resonance --model zero-restitution: the clearance G, m")
      ->check(finite_in(0.0, 100.0));
  sweep->add_option("--grid", sweep_request.grid,
                    "a scene key and its values, section.key=v1,v2,...; repeated: every combination");
  sweep->add_option("--zip", sweep_request.zip,
                    "a scene key and its values, section.key=v1,v2,...; repeated: the values go together (equal "
                    "counts), one of each per case");
  sweep->add_option("--shard", sweep_request.shard,
                    "K/N (1 <= K <= N): only the points whose index % N is K - 1, for job arrays; pdem merge joins "
                    "the N shards")
      ->check(not_empty);
  sweep->add_option("--threads", sweep_request.threads, "threads (0: all cores)")->check(CLI::Range(0, 4096));
  sweep->add_flag("--continue", sweep_request.continued,
                  "each case's frequencies in the order given, each starting where the one before ended (an up- or "
                  "down-sweep; the cases in parallel; no --shard)");
  sweep->add_flag("--plot", sweep_options.plot, "write PNG plots of the FRF and the energy per cycle (with --out)");
  sweep->footer(
      "Cases: every combination of the --grid axes (the first varies slowest), each crossed with the --zip values "
      "(varying fastest); a key is given once in all. Points: each case's frequencies in the order given, numbered "
      "from 0 in this order (the field index); a point's keys are the --grid keys, then the --zip keys.");

  auto* merge =
      app.add_subcommand("merge", "The shards of one sweep (pdem sweep --shard K/N) into the unsharded output");
  std::vector<std::string> merge_folders;
  std::string merge_out;
  merge->add_option("DIR", merge_folders, "the shards' output folders (DIR/sweep.json), all N of them")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", merge_out, "output folder (created) for sweep.json and sweep.csv")
      ->required()
      ->check(not_empty);
  merge->footer(
      "The shards must be one sweep's: the same meta apart from meta.shard, every shard 1..N once, every point index "
      "once (otherwise exit 2, nothing written). The output equals the unsharded sweep's but for the points' wall_s.");

  auto* trace = app.add_subcommand("trace", "Time series in the stationary state (paper Fig. 2b-d)");
  add_common(trace, trace_options, true);
  trace->add_option("--f", trace_frequency, "drive frequency, Hz")->required()->check(finite_in(0.0, 10000.0, true));
  trace->add_option("--cycles", trace_cycles, "cycles to record")->check(CLI::Range(1, 1000));
  trace->add_flag("--plot", trace_options.plot, "write a PNG of the trace (with --out)");
  pdem::damper::StateFiles trace_files;
  add_dump(trace, trace_files);

  auto* model = app.add_subcommand(
      "model", "Reference models: sdof (the empty and the M + m_p enclosure, exact) or zero-restitution (one plastic "
               "mass in the clearance, event-driven, exact)");
  add_common(model, model_options, false);
  pdem::damper::ModelOptions zero_restitution_options;
  std::string model_scene;
  double clearance = std::nan("");
  model->add_option("MODEL", model_name, "sdof or zero-restitution")->required();
  model->add_option("SCENE", model_scene, "scene file (TOML) or name; or --scene; default: the paper's optimum")
      ->transform(scene_file);
  model->add_option("--f", model_frequencies, "frequencies, a:b:step or v1,v2,... (Hz)")->required();
  model->add_option("--clearance", clearance,
                    "zero-restitution: the mass's travel G, m (default: L_z minus pdem's settled bed)")
      ->check(finite_in(0.0, 100.0));
  model->add_option("--cycles", zero_restitution_options.measured_cycles,
                    "zero-restitution: drive cycles measured after the transient (default 1000)");
  model->add_option("--transient", zero_restitution_options.transient_cycles,
                    "zero-restitution: cycles discarded first (default 0: 30 free decay times 2M/C, at least 100)");

  auto* resonance = app.add_subcommand("resonance", "f_r and z_r: the peak of the stationary frequency response");
  CommonOptions resonance_common;
  pdem::damper::ResonanceCommandOptions resonance_options;
  double resonance_clearance = std::nan("");
  add_common(resonance, resonance_common, true);
  resonance->add_option("--model", resonance_options.model, "dem (default) or zero-restitution");
  resonance->add_option("--f", resonance_options.range,
                        "search range a:b, Hz (default 0.8 f_n(M + m_p) to 1.2 f_n(M); widened if the peak is at its edge)");
  resonance->add_option("--df", resonance_options.tolerance, "frequency tolerance, Hz (default 0.02)");
  resonance->add_option("--grid-points", resonance_options.grid_points,
                        "points of the bracketing grid over the range (default 9 for dem, 81 for zero-restitution)");
  resonance->add_option("--clearance", resonance_clearance,
                        "zero-restitution: the mass's travel G, m (default: L_z minus pdem's settled bed)")
      ->check(finite_in(0.0, 100.0));
  resonance->add_option("--threads", resonance_options.threads, "threads (0: all cores)")->check(CLI::Range(0, 4096));

  auto* check = app.add_subcommand(
      "check", "Energy-balance regression: reruns the points of a pdem result and compares every field within "
               "tolerances from its uncertainties (exit 0: all agree, 1: some differ)");
  pdem::damper::CheckOptions check_options;
  check->add_option("REF", check_options.reference, "a pdem result: run.json or sweep.json")->required();
  check->add_option("--points", check_options.points, "the points to rerun, by index, each once (default: all)")
      ->check(whole_number);
  check->add_option("--threads", check_options.threads, "points in parallel (0: all cores)")->check(CLI::Range(0, 4096));
  check->add_flag("--json", check_options.json, "print the comparison as one JSON document");

  auto* bench = app.add_subcommand(
      "bench", "The cost of a scene's time steps: drive, neighbour-list builds and settling apart, as Google "
               "Benchmark JSON on stdout");
  CommonOptions bench_options;
  double bench_frequency = std::nan("");
  std::int64_t bench_steps = 0;
  int bench_repetitions = 5;
  bench->add_option("SCENE", bench_options.scene_path, "scene file (TOML), or an installed scene's name")
      ->required()
      ->transform(scene_file);
  bench->add_option("--set", bench_options.overrides, "override a scene key, section.key=value");
  bench->add_option("--out", bench_options.out, "output folder (created) for bench.json; nothing is written on error")
      ->check(not_empty);
  bench->add_option("--f", bench_frequency, "drive frequency, Hz (default: the scene's drive.frequency)")
      ->check(finite_in(0.0, 10000.0, true));
  bench->add_option("--steps", bench_steps,
                    "drive steps per repetition (default 0: one drive period's, at most 2e7 particle-steps, at least 100)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000000}));
  bench->add_option("--repetitions", bench_repetitions, "timed repetitions (default 5)")->check(CLI::Range(1, 1000));

  auto* demo = app.add_subcommand("demo", "The README's main job: the paper's optimum damper around resonance");
  std::string demo_out;
  demo->add_option("--out", demo_out, "output folder (default: pdem-demo-DATE-TIME)")->check(not_empty);
  demo->add_option("--threads", threads, "threads (0: all cores)")->check(CLI::Range(0, 4096));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (code != 0) return exit_bad_input;
    // --help or --version: their text is the result, and one that cannot be written is a failure.
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      std::cerr << "pdem: error: cannot write to standard output\n";
      return exit_run_failed;
    }
    return 0;
  }

  int code = 0;
  try {
    if (collide->parsed()) {
      const Scene scene = scene_with_overrides(collide_scene, collide_sets);
      if (std::isfinite(angle)) {
        const double speed = setup.normal_speed;
        setup.normal_speed = speed * std::cos(angle * std::numbers::pi / 180.0);
        setup.tangential_speed = speed * std::sin(angle * std::numbers::pi / 180.0);
      }
      const auto result = pdem::damper::run_collision(scene, setup);
      if (collide_json)
        std::cout << pdem::damper::collision_json(result).dump(2) << "\n";
      else
        print_collision(setup, result);
    } else if (run->parsed()) {
      code = pdem::damper::run_command(run_options, run_frequency, run_state);
    } else if (sweep->parsed()) {
      if (!std::isnan(sweep_clearance)) sweep_request.search.clearance = sweep_clearance;
      if (sweep->count("--df") > 0 && !sweep_request.resonance)
        throw pdem::damper::SceneError("--df belongs to a resonance sweep: add --resonance");
      code = pdem::damper::sweep_command(sweep_options, sweep_request);
    } else if (merge->parsed()) {
      code = pdem::damper::merge_command(merge_folders, merge_out);
    } else if (trace->parsed()) {
      code = pdem::damper::trace_command(trace_options, trace_frequency, trace_cycles, trace_files);
    } else if (model->parsed()) {
      if (!model_scene.empty()) {
        if (!model_options.scene_path.empty())
          throw pdem::damper::SceneError("give the scene either as SCENE or as --scene, not both");
        model_options.scene_path = model_scene;
      }
      if (!std::isnan(clearance)) zero_restitution_options.clearance = clearance;
      code = pdem::damper::model_command(model_options, model_name, model_frequencies, zero_restitution_options);
    } else if (resonance->parsed()) {
      if (!std::isnan(resonance_clearance)) resonance_options.clearance = resonance_clearance;
      code = pdem::damper::resonance_command(resonance_common, resonance_options);
    } else if (check->parsed()) {
      code = pdem::damper::check_command(check_options);
    } else if (bench->parsed()) {
      code = pdem::damper::bench_command(bench_options, bench_frequency, bench_steps, bench_repetitions);
    } else if (demo->parsed()) {
      code = pdem::damper::demo_command(demo_out, threads);
    }
  } catch (const pdem::damper::SceneError& e) {
    std::cerr << "pdem: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const pdem::Error& e) {
    std::cerr << "pdem: error: " << e.what() << "\n";
    return e.kind() == pdem::ErrorKind::invalid_argument ? exit_bad_input : exit_run_failed;
  } catch (const std::exception& e) {  // output folder or file errors
    std::cerr << "pdem: error: " << e.what() << "\n";
    return exit_run_failed;
  }
  // A result that could not be printed (a full disk, a closed pipe) is a failed run, not a success.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "pdem: error: cannot write the result to standard output\n";
    return exit_run_failed;
  }
  return code;
}
