// SPDX-License-Identifier: MIT
#include "commands.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "collision.hpp"
#include "csv_header.hpp"
#include "damper.hpp"
#include "measurement.hpp"
#include "merge.hpp"
#include "model_device.hpp"
#include "model_output.hpp"
#include "output.hpp"
#include "output_folder.hpp"
#include "parallel_for.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/threads.hpp"
#include "resonance_run.hpp"
#include "resonance_sweep.hpp"
#include "scene.hpp"
#include "scene_bench.hpp"
#include "sdof.hpp"
#include "state_file.hpp"
#include "sweep.hpp"
#include "trace.hpp"

#ifndef PDEM_PLOT_SCRIPTS
#define PDEM_PLOT_SCRIPTS "perf"
#endif
#ifndef PDEM_VERSION
#define PDEM_VERSION "unknown"
#endif
#include "pdem_commit.hpp"  // PDEM_COMMIT, generated at build time

namespace pdem::damper {

nlohmann::json result_meta(const std::string& scene_path, const std::vector<std::string>& overrides, const Scene& s) {
  // The kernel's instruction set rounds differently: shards of one sweep run with different ones are not one sweep.
  const InstructionSet set = s.system_config().instruction_set;
  return {{"schema_version", output_schema_version},
          {"pdem", PDEM_VERSION},
          {"commit", PDEM_COMMIT},
          {"instruction_set", instruction_set_name(set == InstructionSet::automatic ? detect_instruction_set() : set)},
          {"threads", {{"kernel", s.run.kernel_threads}}},
          {"scene", scene_path.empty() ? "built-in defaults (paper optimum)" : scene_path},
          {"overrides", overrides},
          {"scene_resolved", resolved_scene_json(s)},
          {"seed", s.grains.seed},
          {"drive_mode", s.drive.mode},
          {"grains", s.grains.count},
          {"grain_mass", s.grain_mass()},
          {"grains_resolved", grains_json(s)},
          {"enclosure",
           {{"mass", s.enclosure.mass},
            {"spring", s.enclosure.spring},
            {"dashpot", s.enclosure.dashpot},
            {"height", s.enclosure.height},
            {"side", s.enclosure.side}}},
          {"amplitude", s.drive.amplitude}};
}

namespace {

Scene scene_from(const CommonOptions& o) {
  // Checked first, as every option is, so that nothing runs for figures that could not be written.
  if (o.plot && o.out.empty()) throw SceneError("--plot needs --out DIR: the figures are written there");
  Scene scene = o.scene_path.empty() ? Scene{} : load_scene(o.scene_path);
  for (const auto& assignment : o.overrides) apply_override(scene, assignment);
  return scene;
}

nlohmann::json meta(const CommonOptions& o, const Scene& s) { return result_meta(o.scene_path, o.overrides, s); }

// This executable's path, for plot scripts that run pdem themselves and to find them.
std::string own_executable() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("pdem") : path.string();
}

// A plot script: installed beside this executable (PREFIX/bin/pdem reads
// PREFIX/share/pdem/plot), else in the source tree it was built from.
std::string plot_script(const std::string& script) {
  const std::filesystem::path installed =
      std::filesystem::path(own_executable()).parent_path().parent_path() / "share" / "pdem" / "plot" / script;
  std::error_code error;
  if (std::filesystem::exists(installed, error)) return installed.string();
  return std::string(PDEM_PLOT_SCRIPTS) + "/" + script;
}

// Runs a plot script with Debian's python3 (matplotlib), its arguments
// passed as they are (no shell); a missing interpreter or library is
// reported, not fatal.
void plot(const std::string& script, const std::vector<std::string>& arguments) {
  const std::string python = "/usr/bin/python3", path = plot_script(script);
  if (!std::filesystem::exists(python) || !std::filesystem::exists(path)) {
    std::cerr << "pdem: no plot: needs " << python << " and " << path << "\n";
    return;
  }
  std::vector<std::string> words{python, path};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    ::execv(python.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::cerr << "pdem: the plot script " << path << " failed\n";
}

// A sweep's points in parallel: --threads, else run.threads (0: all cores).
int sweep_threads(int option, const Scene& scene) {
  const std::int64_t threads = option > 0 ? option : scene.run.threads;
  return threads > 0 ? static_cast<int>(threads) : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// The time step's accuracy (collision.hpp), on stderr before a run with grains.
void print_time_step_advice(const Scene& scene) {
  if (scene.grains.count == 0) return;
  TimeStepAdvice a{};
  try {
    a = time_step_advice(scene);
  } catch (const std::exception& e) {  // advice only: the run reports what fails in it
    std::fprintf(stderr, "pdem: no time-step advice: the test collision failed (%s)\n", e.what());
    return;
  }
  std::fprintf(stderr,
               "pdem: time step %.3g s = t_c / %.3g: a head-on collision of two grains at 1 m/s has e_n = %.6f, "
               "up to %.2g from its value at dt / 16 and a ledger residual of up to %.2g of its energy (over %d phases of "
               "the step where the contact begins)\n",
               a.dt, a.contact_time / a.dt, a.e_n, a.e_n_error, a.residual_fraction, advice_phases);
}

// One point's kernel threads from run.threads (0: all cores), at most the
// kernel's 256 (a System still takes fewer where the system cannot start them).
int kernel_threads(std::int64_t threads) {
  return static_cast<int>(
      std::clamp<std::int64_t>(threads > 0 ? threads : pdem::processors(), 1, pdem::max_kernel_threads));
}

void print_points(const std::vector<SweepPoint>& points) {
  std::printf("%10s %12s %8s %12s %9s %7s %10s %10s %10s %10s %10s  %s\n", "f (Hz)", "z_amp (m)", "2se (%)",
              "empty (m)", "z/empty", "cycles", "E_coll", "E_fric", "E_dashpot", "W_base", "residual", "stationarity");
  for (const SweepPoint& p : points) {
    const PointResult& r = p.result;
    std::string grid;
    for (const auto& [k, v] : p.grid) grid += " " + k + "=" + v;
    if (!p.error.empty()) {
      std::printf("%10.4g   failed (see error in the output)%s\n", r.f, grid.c_str());
      continue;
    }
    std::printf("%10.4g %12.6g %8.2f %12.6g %9.4f %5lld%s %10.4g %10.4g %10.4g %10.4g %10.3g  %s%s\n", r.f, r.z_amp,
                200.0 * r.z_amp_sem / r.z_amp, r.z_amp_empty, r.z_amp / r.z_amp_empty,
                static_cast<long long>(r.cycles), r.converged ? "  " : " !", r.E_coll, r.E_fric, r.E_dashpot,
                r.W_base, r.ledger_residual, r.stationarity.c_str(), grid.c_str());
  }
  std::printf("(energies in J per cycle; 2se: two standard errors of z_amp; '!' marks a point that is not stationary, "
              "docs/stationarity.md)\n");
}

std::string format_duration(double seconds) {
  char b[64];
  if (seconds < 120) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else std::snprintf(b, sizeof b, "%.1f min", seconds / 60.0);
  return b;
}

std::vector<SweepPoint> sweep_with_progress(const std::vector<SweepCase>& cases, const std::vector<double>& f,
                                            int threads, const Shard& shard, DriveStart start = DriveStart::settled) {
  const auto started = std::chrono::steady_clock::now();
  return run_sweep(cases, f, threads, shard, [&](std::size_t done, std::size_t total, const SweepPoint& p) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    if (!p.error.empty()) {
      std::fprintf(stderr, "pdem: [%zu/%zu] f = %g Hz failed: %s; about %s left\n", done, total, p.result.f,
                   p.error.c_str(), format_duration(left).c_str());
      return;
    }
    std::fprintf(stderr, "pdem: [%zu/%zu] f = %g Hz: z_amp = %.5g m after %lld cycles%s; about %s left\n", done,
                 total, p.result.f, p.result.z_amp, static_cast<long long>(p.result.cycles),
                 p.result.converged ? "" : " (not converged)", format_duration(left).c_str());
  }, start);
}

// A sweep's outcome: 0 if every point was measured; 1 if some failed (each
// named on stderr; the others are written, the failed ones flagged). If every
// point failed there is nothing to write: the first failure is thrown; but a
// shard writes its failed points, which pdem merge needs for the whole sweep.
int sweep_outcome(const std::vector<SweepPoint>& points, bool sharded) {
  std::size_t failed = 0;
  for (const SweepPoint& p : points) failed += !p.error.empty();
  if (failed == 0) return 0;
  if (failed == points.size() && !sharded)
    throw std::runtime_error("every point of the sweep failed; the first: " + points.front().error);
  for (const SweepPoint& p : points)
    if (!p.error.empty()) std::fprintf(stderr, "pdem: error: %s\n", p.error.c_str());
  std::fprintf(stderr, "pdem: %zu of %zu points failed; the others are written, the failed ones with their error\n",
               failed, points.size());
  return 1;
}

std::vector<std::string> points_files(const std::string& name) { return {name + ".csv", name + ".json"}; }

void write_points(OutputFolder& folder, const std::string& name, const nlohmann::json& document,
                  const std::vector<SweepPoint>& points) {
  const std::string csv = points_csv(points);
  nlohmann::json with_units = document;
  with_units["units"] = csv_units(csv);
  folder.write({{name + ".csv", csv}, {name + ".json", with_units.dump(2) + "\n"}});
}

nlohmann::json points_document(const CommonOptions& o, const Scene& s, const std::vector<SweepPoint>& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const SweepPoint& p : points) list.push_back(point_json(p));
  return {{"meta", meta(o, s)}, {"points", list}, {"units", csv_units(points_csv(points))}};
}

// The resonance search's options from the command line's.
ResonanceOptions resonance_options(const ResonanceCommandOptions& c) {
  ResonanceOptions o;
  if (c.model == "dem") o.model = ResponseModel::dem;
  else if (c.model == "zero-restitution") o.model = ResponseModel::zero_restitution;
  else throw SceneError("--model must be \"dem\" or \"zero-restitution\" (got \"" + c.model + "\")");
  if (!c.range.empty()) {
    // Two numbers and one colon; the message echoes what was typed.
    const auto colon = c.range.find(':');
    std::vector<double> ends;
    try {
      if (colon != std::string::npos && c.range.find(':', colon + 1) == std::string::npos)
        ends = parse_list(c.range.substr(0, colon) + "," + c.range.substr(colon + 1), "--f");
    } catch (const SceneError&) {
      ends.clear();
    }
    if (ends.size() != 2 || !(ends[0] > 0.0 && ends[1] > ends[0] && ends[1] <= 10000.0))
      throw SceneError("--f must be a range a:b with 0 < a < b <= 10000 Hz (got '" + c.range.substr(0, 64) + "')");
    o.f_low = ends[0], o.f_high = ends[1];
  }
  o.tolerance = c.tolerance;
  o.grid_points = c.grid_points;
  o.clearance = c.clearance;
  o.threads = c.threads;
  check_resonance_options(o);
  return o;
}

}  // namespace

namespace {

// The folder a file option's file goes in ("." for a bare name; empty for no file).
std::string folder_of(const std::string& file) {
  if (file.empty()) return {};
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// --dump's observer: each frame appended to `frames`, refused past 2 GiB
// (before the append, so that the string's growth stays within 4 GiB).
std::function<void(Damper&)> trajectory_recorder(std::string& frames) {
  return [&frames](Damper& damper) {
    const std::string frame = extended_xyz(damper.grains_state());
    if (frames.size() + frame.size() > (std::size_t{1} << 31))
      throw std::runtime_error("--dump: the trajectory would pass 2 GiB; take fewer frames (a larger --every)");
    frames += frame;
  };
}

}  // namespace

int run_command(const CommonOptions& o, double frequency, const StateFiles& state) {
  Scene scene = scene_from(o);
  scene.run.kernel_threads = kernel_threads(scene.run.threads);
  std::vector<std::string> files = points_files("run");
  files.push_back("cycles.csv");
  OutputFolder out(o.out, files);
  // --write-state's and --dump's files, checked (and their folders created) before the run.
  const std::filesystem::path end_path(state.end), dump_path(state.dump);
  OutputFolder end_folder(folder_of(state.end), {end_path.filename().string()}, "--write-state");
  OutputFolder dump_folder(folder_of(state.dump), {dump_path.filename().string()}, "--dump");
  if (state.resume && state.start.empty()) throw SceneError("--continue needs --state FILE: the state to go on from");
  std::error_code same_error;
  if (!out.empty() && !state.end.empty() &&
      std::filesystem::equivalent(out.path(), end_folder.path(), same_error) &&
      std::find(files.begin(), files.end(), end_path.filename().string()) != files.end())
    throw SceneError("--write-state " + state.end + " is one of the run's outputs in --out " + o.out +
                     ": write the state elsewhere");
  std::optional<GrainsState> start;
  if (!state.start.empty()) start = read_extended_xyz(state.start);
  const double f = std::isfinite(frequency) ? frequency : scene.drive.frequency;
  if (!(f > 0.0)) throw SceneError("--f must be > 0 Hz");
  check_point_budget(scene, f);
  print_time_step_advice(scene);
  GrainsState end;
  PointRunExtras extras;
  extras.start = start ? &*start : nullptr;
  extras.resume = state.resume;
  extras.end = &end;
  std::string frames;
  if (!state.dump.empty()) extras.observer = trajectory_recorder(frames), extras.observe_every = state.every;
  const PointResult r = run_point(
      scene, f,
      [](std::int64_t cycles, const StationarityVerdict& v) {
        std::fprintf(stderr, "pdem: %lld cycles, window from cycle %zu: mean %.6g +- %.2g %% (two standard errors); %s%s%s\n",
                     static_cast<long long>(cycles), v.window_start + 1, v.response.mean,
                     200.0 * v.response.sem / std::fabs(v.response.mean), stationarity_name(v.status),
                     v.reason.empty() ? "" : ": ", v.reason.c_str());
      },
      extras);
  const std::vector<SweepPoint> points{{{}, r, 0, {}}};
  nlohmann::json document = points_document(o, scene, points);
  // A run from a state file is not the scene's own: pdem check refuses it.
  if (!state.start.empty()) document["meta"]["state"] = state.start;
  if (state.resume) document["meta"]["continued_from_state"] = true;
  // The state and the trajectory first (docs/output.md): where they cannot be written, nothing is.
  end_folder.write({{end_path.filename().string(), extended_xyz(end)}});
  dump_folder.write({{dump_path.filename().string(), frames}});
  const std::string cycles = cycles_csv(r);
  document["units"].update(csv_units(cycles));  // run.csv's columns and cycles.csv's
  try {
    out.write({{"run.csv", points_csv(points)}, {"run.json", document.dump(2) + "\n"}, {"cycles.csv", cycles}});
  } catch (const std::runtime_error& e) {
    if (state.end.empty()) throw;
    throw std::runtime_error(std::string(e.what()) + " in " + o.out + " (the state " + state.end + " was written)");
  }
  if (o.json) std::cout << document.dump(2) << "\n";
  else print_points(points);
  return 0;
}

namespace {

int resonance_sweep_command(const CommonOptions& o, const SweepOptions& options, const Scene& scene,
                            const std::vector<GridAxis>& grid, const std::vector<GridAxis>& zip,
                            const std::vector<SweepCase>& cases, const Shard& shard) {
  ResonanceCommandOptions search = options.search;
  search.range = options.frequencies;
  search.threads = sweep_threads(options.threads, scene);
  const ResonanceOptions resonance = resonance_options(search);
  OutputFolder out(o.out, {"resonance.csv", "resonance.json"});
  const auto started = std::chrono::steady_clock::now();
  nlohmann::json document = points_document(o, scene, {});
  document.erase("points");
  document["meta"]["sweep"] = sweep_meta({}, grid, zip, cases);
  document["meta"]["resonance"] = {{"model", search.model}, {"range", search.range}, {"df", search.tolerance},
                                   {"grid_points", search.grid_points}};
  if (!options.shard.empty())
    document["meta"]["shard"] = {{"K", shard.index}, {"N", shard.count}, {"cases_total", cases.size()}};
  document["cases"] = run_resonance_sweep(cases, resonance, shard, [&](std::size_t done, std::size_t total,
                                                                       const nlohmann::json& c) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!c.at("error").is_null()) {
      std::fprintf(stderr, "pdem: [%zu/%zu] failed: %s\n", done, total, c.at("error").get<std::string>().c_str());
      return;
    }
    std::fprintf(stderr, "pdem: [%zu/%zu] case %zu: f_r = %.5g Hz, z_r = %.5g m from %zu points; about %s left\n", done,
                 total, c.at("index").get<std::size_t>(), c.at("f_r").get<double>(), c.at("z_r").get<double>(),
                 c.at("evaluations").get<std::size_t>(),
                 format_duration(elapsed / static_cast<double>(done) * static_cast<double>(total - done)).c_str());
  });
  std::size_t failed = 0;
  for (const nlohmann::json& c : document["cases"]) failed += c.at("error").is_null() ? 0 : 1;
  if (failed > 0 && failed == document["cases"].size() && options.shard.empty())  // a shard writes them for merge
    throw std::runtime_error("every case of the sweep failed; the first: " +
                             document["cases"].front().at("error").get<std::string>());
  const std::string csv = resonance_csv(document);
  document["units"] = csv_units(csv);
  out.write({{"resonance.csv", csv}, {"resonance.json", document.dump(2) + "\n"}});
  if (o.json) std::cout << document.dump(2) << "\n";
  else
    std::cout << csv;
  for (const nlohmann::json& c : document["cases"])
    if (!c.at("error").is_null()) std::fprintf(stderr, "pdem: error: %s\n", c.at("error").get<std::string>().c_str());
  if (failed > 0)
    std::fprintf(stderr, "pdem: %zu of %zu cases failed; the others are written, the failed ones with their error\n",
                 failed, document["cases"].size());
  return failed > 0 ? 1 : 0;
}

}  // namespace

int sweep_command(const CommonOptions& o, const SweepOptions& options) {
  const Scene scene = scene_from(o);
  std::vector<GridAxis> grid, zip;
  for (const auto& g : options.grid) grid.push_back(parse_grid(g, "--grid"));
  for (const auto& z : options.zip) zip.push_back(parse_grid(z, "--zip"));
  const Shard shard = options.shard.empty() ? Shard{} : parse_shard(options.shard);
  if (options.resonance && options.continued)
    throw SceneError("--continue belongs to a sweep over --f: a resonance search (--resonance) runs its own points");
  const std::vector<SweepCase> cases = sweep_cases(scene, grid, zip);
  if (options.resonance) return resonance_sweep_command(o, options, scene, grid, zip, cases, shard);
  if (options.search.model != "dem" || options.search.grid_points != 0 || options.search.clearance)
    throw SceneError("--model, --grid-points and --clearance belong to a resonance sweep: add --resonance");
  if (options.frequencies.empty()) throw SceneError("pdem sweep needs --f (or --resonance)");
  if (options.continued && !options.shard.empty())
    throw SceneError("--continue and --shard exclude each other: a continued sweep's points depend on each other");
  const std::vector<double> f = parse_list(options.frequencies, "--f");
  for (const SweepCase& c : cases)  // every point's budget before the first is run
    for (const double x : f) check_point_budget(c.scene, x);
  print_time_step_advice(scene);
  OutputFolder out(o.out, points_files("sweep"));
  const int threads = sweep_threads(options.threads, scene);
  const std::vector<SweepPoint> points =
      sweep_with_progress(cases, f, threads, shard, options.continued ? DriveStart::continued : DriveStart::settled);
  const int outcome = sweep_outcome(points, !options.shard.empty());
  nlohmann::json document = points_document(o, scene, points);
  document["meta"]["threads"]["points"] = threads;
  document["meta"]["sweep"] = sweep_meta(f, grid, zip, cases);
  document["meta"]["sweep"]["continued"] = options.continued;
  if (!options.shard.empty())
    document["meta"]["shard"] = {{"K", shard.index}, {"N", shard.count}, {"points_total", cases.size() * f.size()}};
  if (!out.empty()) {
    write_points(out, "sweep", document, points);
    if (o.plot) plot("plot_sweep.py", {o.out + "/sweep.json", o.out + "/sweep", own_executable()});
  }
  if (o.json) std::cout << document.dump(2) << "\n";
  else print_points(points);
  return outcome;
}

int merge_command(const std::vector<std::string>& folders, const std::string& out) {
  // Writing the merge over a shard would replace that shard's points with the merge.
  std::error_code error;
  for (const std::string& shard : folders)
    if (std::filesystem::exists(out, error) && std::filesystem::equivalent(shard, out, error))
      throw SceneError("pdem merge: --out " + out + " is one of the shards; merge into another folder");
  // A resonance sweep's shards hold resonance.json, a sweep's sweep.json.
  if (!folders.empty() && std::filesystem::exists(folders.front() + "/resonance.json")) {
    OutputFolder folder(out, {"resonance.csv", "resonance.json"});
    nlohmann::json merged = merge_resonance_shards(folders);
    const std::string csv = resonance_csv(merged);
    merged["units"] = csv_units(csv);
    folder.write({{"resonance.csv", csv}, {"resonance.json", merged.dump(2) + "\n"}});
    std::printf("merged %zu shards, %zu cases, into %s/resonance.json and resonance.csv\n", folders.size(),
                merged.at("cases").size(), out.c_str());
    return 0;
  }
  OutputFolder folder(out, points_files("sweep"));
  const MergedSweep merged = merge_shards(folders);
  write_points(folder, "sweep", merged.document, merged.points);
  std::printf("merged %zu shards, %zu points, into %s/sweep.json and sweep.csv\n", folders.size(),
              merged.points.size(), out.c_str());
  return 0;
}

namespace {

// The first value of a /proc/cpuinfo field ("model name", "cpu MHz"); empty if absent.
std::string cpu_info(const std::string& field) {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field, 0) == 0 && line.find(':') != std::string::npos) {
      const std::string value = line.substr(line.find(':') + 1);
      return value.substr(std::min(value.size(), value.find_first_not_of(' ')));
    }
  return {};
}

// Google Benchmark's "context", with pdem's meta added.
nlohmann::json bench_context(const CommonOptions& o, const Scene& scene, const SceneBench& b) {
  char date[64], host[256] = "";
  const std::time_t now = std::time(nullptr);
  // Google Benchmark's form, 2026-12-18T06:19:59+00:00.
  std::size_t length = std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&now));
  if (length >= 5 && length + 1 < sizeof date) {
    for (std::size_t k = length + 1; k > length - 2; --k) date[k] = date[k - 1];
    date[length - 2] = ':';
  }
  ::gethostname(host, sizeof host - 1);
  const std::string mhz = cpu_info("cpu MHz");
  double load[3] = {0, 0, 0};
  if (::getloadavg(load, 3) != 3) load[0] = load[1] = load[2] = 0;
  return {{"date", date},
          {"host_name", host},
          {"executable", own_executable()},
          {"num_cpus", std::thread::hardware_concurrency()},
          {"mhz_per_cpu", mhz.empty() ? 0 : static_cast<int>(std::atof(mhz.c_str()))},
          {"caches", nlohmann::json::array()},
          {"load_avg", {load[0], load[1], load[2]}},
#ifdef NDEBUG
          {"library_build_type", "release"},
#else
          {"library_build_type", "debug"},
#endif
          {"cpu_model", cpu_info("model name")},
          {"drive_frequency", b.frequency},
          {"warmup_steps", b.warmup_steps},
          {"pdem", meta(o, scene)}};
}

}  // namespace

int bench_command(const CommonOptions& o, double frequency, std::int64_t steps, int repetitions) {
  Scene scene = scene_from(o);
  scene.run.kernel_threads = kernel_threads(scene.run.threads);
  OutputFolder out(o.out, {"bench.json"});
  const double f = std::isfinite(frequency) ? frequency : scene.drive.frequency;
  std::fprintf(stderr, "pdem bench: settling %lld grains, then %d repetitions of the drive at %g Hz\n",
               static_cast<long long>(scene.grains.count), repetitions, f);
  const SceneBench b = bench_scene(scene, f, steps, repetitions);
  const nlohmann::json document{{"context", bench_context(o, scene, b)}, {"benchmarks", bench_benchmarks(scene, b)}};
  out.write({{"bench.json", document.dump(2) + "\n"}});
  std::cout << document.dump(2) << "\n";
  for (const nlohmann::json& e : document["benchmarks"])
    if (e.value("aggregate_name", "") == "median")
      std::fprintf(stderr, "pdem bench: %s: %.4g ns a step (median of %d), %.4g ns a particle-step, %s kernel\n",
                   e["run_name"].get<std::string>().c_str(), e["real_time"].get<double>(), repetitions,
                   e["time_per_particle_step_ns"].get<double>(), b.instruction_set.c_str());
  return 0;
}

int trace_command(const CommonOptions& o, double frequency, int cycles, const StateFiles& files) {
  Scene scene = scene_from(o);
  scene.run.kernel_threads = kernel_threads(scene.run.threads);
  if (!(frequency > 0.0)) throw SceneError("--f must be > 0 Hz");
  OutputFolder out(o.out, {"trace.csv", "trace.json"});
  const std::filesystem::path dump_path(files.dump);
  OutputFolder dump_folder(folder_of(files.dump), {dump_path.filename().string()}, "--dump");
  std::string frames;
  const Trace trace =
      record_trace(scene, frequency, cycles, 200,
                   files.dump.empty() ? std::function<void(Damper&)>() : trajectory_recorder(frames), files.every);
  dump_folder.write({{dump_path.filename().string(), frames}});
  const std::string csv = trace_csv(trace);
  nlohmann::json document = trace_json(trace);
  document["meta"] = meta(o, scene);
  document["units"] = csv_units(csv);
  if (!out.empty()) {
    // trace.json: how the trace ended and its units; the samples are trace.csv's.
    nlohmann::json summary = document;
    summary.erase("samples");
    out.write({{"trace.csv", csv}, {"trace.json", summary.dump(2) + "\n"}});
    if (o.plot) plot("plot_trace.py", {o.out + "/trace.csv", o.out + "/trace"});
  }
  if (o.json) {
    std::cout << document.dump(2) << "\n";
  } else if (o.out.empty()) {
    std::cout << csv;
  } else {
    std::printf("trace of %zu samples over %d cycles at %g Hz written to %s/trace.csv\n", trace.samples.size(),
                cycles, frequency, o.out.c_str());
  }
  return 0;
}

namespace {

// The empty enclosure (M) and the primary-mass-corrected (M + m_p) oscillators, exact.
int sdof_model(const CommonOptions& o, const Scene& s, const std::vector<double>& f) {
  OutputFolder out(o.out, {"model.csv", "model.json"});
  nlohmann::json document = sdof_json(s, f);
  document["meta"] = meta(o, s);
  const std::string csv = sdof_csv(document);
  document["units"] = csv_units(csv);
  out.write({{"model.csv", csv}, {"model.json", document.dump(2) + "\n"}});
  if (o.json) std::cout << document.dump(2) << "\n";
  else std::cout << csv;
  return 0;
}

int zero_restitution_model(const CommonOptions& o, const Scene& s, const std::vector<double>& f,
                           const ModelOptions& options) {
  for (const double x : f)
    if (!(x > 0.0) || x > 10000.0) throw SceneError("--f values must be in (0, 10000] Hz (got " + std::to_string(x) + ")");
  if (options.measured_cycles < 1 || options.measured_cycles > 10000000)
    throw SceneError("--cycles must be in [1, 10000000]");
  if (options.transient_cycles < 0 || options.transient_cycles > 10000000)
    throw SceneError("--transient must be in [0, 10000000] (0: automatic)");
  OutputFolder out(o.out, {"model.csv", "model.json"});
  const ModelDevice m = model_device(s, options.clearance);
  ZeroRestitutionSettings settings;
  settings.measured_cycles = options.measured_cycles;
  settings.transient_cycles = options.transient_cycles;
  std::vector<ZeroRestitutionPoint> points(f.size());
  parallel_for(f.size(), [&](std::size_t k) { points[k] = solve_zero_restitution(m.device, f[k], settings); });
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& p : points) rows.push_back(model_point_json(p));
  nlohmann::json model_meta = meta(o, s);
  model_meta["model"] = "zero-restitution";
  model_meta["clearance"] = m.device.clearance;
  model_meta["clearance_source"] = m.clearance_source;
  model_meta["bed_surface"] = std::isfinite(m.bed_surface) ? nlohmann::json(m.bed_surface) : nlohmann::json(nullptr);
  model_meta["particle_mass"] = m.device.particle_mass;
  const std::string csv = model_points_csv(points);
  const nlohmann::json document{{"meta", model_meta}, {"points", rows}, {"units", csv_units(csv)}};
  out.write({{"model.csv", csv}, {"model.json", document.dump(2) + "\n"}});
  if (o.json) {
    std::cout << document.dump(2) << "\n";
  } else {
    std::printf("zero-restitution model: m_p = %g kg, clearance %.6g m (%s)\n", m.device.particle_mass,
                m.device.clearance, m.clearance_source.c_str());
    std::printf("%10s %12s %14s %10s %10s %10s %8s %8s %7s\n", "f (Hz)", "z_amp (m)", "cycle mean (m)", "E_imp",
                "E_dashpot", "W_base", "floor", "ceiling", "period");
    for (const auto& p : points)
      std::printf("%10.4g %12.6g %14.6g %10.4g %10.4g %10.4g %8.3f %8.3f %7d\n", p.f, p.z_amp, p.z_amp_cycle_mean,
                  p.E_imp, p.E_dashpot, p.W_base, p.impacts_floor, p.impacts_ceiling, p.period);
    std::printf("(energies in J per cycle, impacts per cycle; period in drive cycles, 0: aperiodic)\n");
  }
  return 0;
}

}  // namespace

int model_command(const CommonOptions& o, const std::string& model, const std::string& frequencies,
                  const ModelOptions& options) {
  if (model != "sdof" && model != "zero-restitution")
    throw SceneError("model must be \"sdof\" (the empty and the mass-corrected enclosure) or \"zero-restitution\" "
                     "(the single-particle model; got \"" + model + "\")");
  const Scene s = scene_from(o);
  const std::vector<double> f = parse_list(frequencies, "--f");
  if (model == "sdof") return sdof_model(o, s, f);
  return zero_restitution_model(o, s, f, options);
}

int resonance_command(const CommonOptions& o, const ResonanceCommandOptions& c) {
  const Scene scene = scene_from(o);
  const ResonanceOptions options = resonance_options(c);
  OutputFolder out(o.out, {"resonance.json"});
  const SceneResonance r = scene_resonance(scene, options, [](const ResonanceSample& s) {
    std::fprintf(stderr, "pdem: resonance search: f = %.6g Hz: z_amp = %.6g m\n", s.f, s.z);
  });
  nlohmann::json document = resonance_json(r);
  document["meta"] = meta(o, scene);
  document["meta"]["model"] = c.model;
  document["meta"]["tolerance"] = c.tolerance;
  out.write({{"resonance.json", document.dump(2) + "\n"}});
  if (o.json) {
    std::cout << document.dump(2) << "\n";
  } else {
    const ResonanceResult& s = r.search;
    std::printf("resonance (%s): f_r = %.5g Hz +- %.3g Hz, z_r = %.6g m +- %.3g m, from %zu points%s\n", c.model.c_str(),
                s.f_r, s.f_r_uncertainty, s.z_r, s.z_r_error, s.points.size(),
                s.resolved ? "" : (s.noise_limited ? " (the scatter of z_amp limits f_r beyond --df)"
                                                   : " (not resolved: the peak lies at the range's edge or the budget ran out)"));
    if (r.model_device)
      std::printf("clearance %.6g m (%s)\n", r.model_device->device.clearance, r.model_device->clearance_source.c_str());
  }
  return 0;
}

int demo_command(const std::string& out, int threads) {
  const auto started = std::chrono::steady_clock::now();
  std::string folder = out;
  if (folder.empty()) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    folder = std::string("pdem-demo-") + stamp;
  }
  CommonOptions o;
  o.out = folder;
  OutputFolder output(folder, points_files("sweep"));
  const Scene scene;  // the paper's optimum device
  std::printf("pdem demo: the paper's optimum particle damper (N = %lld, L_z = %g m, gamma_n = %g, gamma_t = %g)\n",
              static_cast<long long>(scene.grains.count), scene.enclosure.height, scene.contact.gamma_n,
              scene.contact.gamma_t);
  std::printf("a coarse frequency sweep around resonance, each point run to its stationary state; results in %s/\n\n",
              folder.c_str());
  std::fflush(stdout);
  const std::vector<double> f{10, 12, 13, 14, 15, 16, 17, 19};
  const std::vector<SweepPoint> points = sweep_with_progress(sweep_cases(scene, {}, {}), f, threads, {});
  const int outcome = sweep_outcome(points, false);
  write_points(output, "sweep", points_document(o, scene, points), points);
  plot("plot_sweep.py", {folder + "/sweep.json", folder + "/sweep", own_executable()});

  std::printf("\n%8s %14s %10s %18s %14s\n", "f (Hz)", "z_amp DEM (mm)", "2 se (%)", "z_amp empty (mm)", "attenuation");
  double peak_dem = 0, peak_empty = 0;
  for (const SweepPoint& p : points) {
    const PointResult& r = p.result;
    if (!p.error.empty()) {
      std::printf("%8.4g   failed\n", r.f);
      continue;
    }
    std::printf("%8.4g %14.4f %10.2f %18.4f %13.2fx  %s\n", r.f, 1e3 * r.z_amp, 200.0 * r.z_amp_sem / r.z_amp,
                1e3 * r.z_amp_empty, r.z_amp_empty / r.z_amp, r.stationarity.c_str());
    peak_dem = std::max(peak_dem, r.z_amp);
  }
  // The analytic resonance of the empty enclosure (not on the coarse grid).
  for (double x = 5; x <= 25; x += 0.001)
    peak_empty = std::max(peak_empty, scene.drive.amplitude * sdof_amplitude_ratio(scene.enclosure.mass, scene.enclosure.spring,
                                                                                   scene.enclosure.dashpot, x));
  std::printf("\nresonant amplitude: DEM %.2f mm on this grid, empty enclosure %.2f mm: the damper cuts it %.1fx\n",
              1e3 * peak_dem, 1e3 * peak_empty, peak_empty / peak_dem);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("wrote %s/sweep.csv, sweep.json and plots; the demo took %s\n", folder.c_str(),
              format_duration(took).c_str());
  return outcome;
}

}  // namespace pdem::damper
