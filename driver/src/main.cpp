// The `pdem` executable: subcommands of DESIGN.md "Driver and CLI".
// Exit codes: 0 success, 1 a run failed (instability), 2 bad input.

#include <CLI/CLI.hpp>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "collision.hpp"
#include "commands.hpp"
#include "pdem/error.hpp"
#include "pdem/instruction_set.hpp"
#include "scene.hpp"

namespace {

using pdem::damper::Scene;

constexpr int exit_bad_input = 2;
constexpr int exit_run_failed = 1;

Scene scene_with_overrides(const std::string& path, const std::vector<std::string>& overrides) {
  Scene scene = path.empty() ? Scene{} : pdem::damper::load_scene(path);
  for (const auto& o : overrides) pdem::damper::apply_override(scene, o);
  return scene;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json collision_json(const pdem::damper::CollisionResult& r) {
  return {{"e_n", r.e_n},
          {"e_t", number_or_null(r.e_t)},
          {"vt_in", r.vt_in},
          {"vt_out", r.vt_out},
          {"w_out", r.w_out},
          {"w2_out", number_or_null(r.w2_out)},
          {"t_contact", r.t_contact},
          {"a_max", r.a_max},
          {"E_coll", r.E_coll},
          {"E_fric", r.E_fric},
          {"E_in", r.E_in},
          {"ledger_residual", r.ledger_residual},
          {"steps", r.steps},
          {"dt", r.dt}};
}

void print_collision(const pdem::damper::CollisionSetup& s, const pdem::damper::CollisionResult& r) {
  std::printf("%s collision, v_n = %g m/s, v_t = %g m/s, w1 = %g rad/s%s\n", s.wall ? "sphere-wall" : "sphere-sphere",
              s.normal_speed, s.tangential_speed, s.spin_1, s.wall ? "" : (", w2 = " + std::to_string(s.spin_2) + " rad/s").c_str());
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
  CLI::App app{"pdem: discrete element simulation of particle dampers"};
  app.set_version_flag("--version", std::string("pdem 0.1.0; force kernel: ") +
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
  collide->add_option("--v0", setup.normal_speed, "normal approach speed, m/s (> 0); with --angle, the impact speed")
      ->required();
  auto* vt_option = collide->add_option("--vt", setup.tangential_speed, "tangential relative velocity of the centres, m/s");
  collide->add_option("--angle", angle, "impact angle from the normal, degrees in [0, 90): v_n = v0 cos, v_t = v0 sin")
      ->excludes(vt_option)
      ->check(CLI::Range(0.0, 89.999));
  collide->add_option("--w1", setup.spin_1, "spin of sphere 1 about y, rad/s");
  collide->add_option("--w2", setup.spin_2, "spin of sphere 2 about y, rad/s");
  collide->add_option("--steps-per-contact", setup.steps_per_contact,
                      "time steps per elastic contact time when run.dt is auto (>= 10)");
  collide->add_option("--scene", collide_scene, "scene file for the contact parameters (default: the paper's)");
  collide->add_option("--set", collide_sets, "override a scene key, section.key=value");
  collide->add_flag("--json", collide_json, "print the result as one JSON document");

  // pdem run / sweep / trace / model
  using pdem::damper::CommonOptions;
  auto add_common = [](CLI::App* command, CommonOptions& o, bool scene_positional) {
    if (scene_positional) command->add_option("SCENE", o.scene_path, "scene file (TOML)")->required()->check(CLI::ExistingFile);
    else command->add_option("--scene", o.scene_path, "scene file (TOML); default: the paper's optimum")->check(CLI::ExistingFile);
    command->add_option("--set", o.overrides, "override a scene key, section.key=value");
    command->add_option("--out", o.out, "output folder (created); nothing is written on error");
    command->add_flag("--json", o.json, "print the result as one JSON document on stdout");
  };
  CommonOptions run_options, sweep_options, trace_options, model_options;
  double run_frequency = std::nan(""), trace_frequency = 0.0;
  std::string sweep_frequencies, model_frequencies, model_name;
  std::vector<std::string> sweep_grid;
  int threads = 0, trace_cycles = 3;

  auto* run = app.add_subcommand("run", "One drive frequency, run to its stationary state");
  add_common(run, run_options, true);
  run->add_option("--f", run_frequency, "drive frequency, Hz (default: the scene's drive.frequency)");

  auto* sweep = app.add_subcommand("sweep", "A frequency list times a grid of scene keys, points in parallel");
  add_common(sweep, sweep_options, true);
  sweep->add_option("--f", sweep_frequencies, "frequencies, a:b:step or v1,v2,... (Hz)")->required();
  sweep->add_option("--grid", sweep_grid, "a scene key and its values, section.key=v1,v2,...");
  sweep->add_option("--threads", threads, "threads (0: all cores)")->check(CLI::Range(0, 4096));
  sweep->add_flag("--plot", sweep_options.plot, "write PNG plots of the FRF and the energy per cycle (with --out)");

  auto* trace = app.add_subcommand("trace", "Time series in the stationary state (paper Fig. 2b-d)");
  add_common(trace, trace_options, true);
  trace->add_option("--f", trace_frequency, "drive frequency, Hz")->required();
  trace->add_option("--cycles", trace_cycles, "cycles to record (1 to 1000)");
  trace->add_flag("--plot", trace_options.plot, "write a PNG of the trace (with --out)");

  auto* model = app.add_subcommand("model", "Reference models: sdof (the empty enclosure, exact)");
  add_common(model, model_options, false);
  model->add_option("MODEL", model_name, "sdof")->required();
  model->add_option("--f", model_frequencies, "frequencies, a:b:step or v1,v2,... (Hz)")->required();

  auto* demo = app.add_subcommand("demo", "The README's main job: the paper's optimum damper around resonance");
  std::string demo_out;
  demo->add_option("--out", demo_out, "output folder (default: pdem-demo-DATE-TIME)");
  demo->add_option("--threads", threads, "threads (0: all cores)")->check(CLI::Range(0, 4096));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }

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
        std::cout << collision_json(result).dump(2) << "\n";
      else
        print_collision(setup, result);
    } else if (run->parsed()) {
      return pdem::damper::run_command(run_options, run_frequency);
    } else if (sweep->parsed()) {
      return pdem::damper::sweep_command(sweep_options, sweep_frequencies, sweep_grid, threads);
    } else if (trace->parsed()) {
      return pdem::damper::trace_command(trace_options, trace_frequency, trace_cycles);
    } else if (model->parsed()) {
      return pdem::damper::model_command(model_options, model_name, model_frequencies);
    } else if (demo->parsed()) {
      return pdem::damper::demo_command(demo_out, threads);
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
  return 0;
}
