// SPDX-License-Identifier: MIT
#pragma once
// The pdem subcommands behind the CLI of DESIGN.md. Each returns the process
// exit code; bad input surfaces as SceneError or pdem::Error (exit 2).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scene.hpp"

namespace pdem::damper {

struct CommonOptions {
  std::string scene_path;             // empty: the built-in defaults (the paper's optimum)
  std::vector<std::string> overrides;  // section.key=value
  std::string out;                    // output folder; empty: none written
  bool json = false;                  // one JSON document on stdout
  bool plot = false;                  // PNG plots (needs /usr/bin/python3 with matplotlib)
};

// `pdem run`'s state files (extended XYZ): the grains to start from, and
// the file for the grains at the end; empty: none.
// pdem run's and pdem trace's grain files (docs/output.md, "State files and trajectories").
struct StateFiles {
  std::string start, end;  // --state, --write-state
  bool resume = false;     // --continue: go on from --state's drive without settling
  std::string dump;        // --dump: the trajectory, multi-frame extended XYZ
  std::int64_t every = 0;  // --every: drive steps between frames (0: 20 frames a cycle)
};
// Every JSON document's meta (docs/output.md): what a program reading it needs
// to know what it holds and to rerun it (pdem check does). scene_path empty:
// the built-in defaults.
nlohmann::json result_meta(const std::string& scene_path, const std::vector<std::string>& overrides, const Scene& s);

int run_command(const CommonOptions& options, double frequency, const StateFiles& state = {});
// `pdem resonance`: f_r and z_r of the DEM or of the zero-restitution model.
struct ResonanceCommandOptions {
  std::string model = "dem";  // dem or zero-restitution
  std::string range;          // a:b (Hz); empty: 0.8 f_n(M + m_p) to 1.2 f_n(M)
  double tolerance = 0.02;    // Hz
  int grid_points = 0;        // 0: the search's default
  std::optional<double> clearance;
  int threads = 0;
};
// pdem sweep's own options.
struct SweepOptions {
  std::string frequencies;        // a:b:step or v1,v2,...
  std::vector<std::string> grid;  // section.key=v1,v2,...: every combination of the axes
  std::vector<std::string> zip;   // section.key=v1,v2,...: the axes' values together, crossed with the grid
  std::string shard;              // K/N; empty: the whole sweep
  int threads = 0;                // 0: all cores
  bool continued = false;         // --continue: each frequency from the previous one's end state
  // --resonance: a resonance search per case instead of the frequency list,
  // whose --f is then the search range a:b (empty: the default range).
  bool resonance = false;
  ResonanceCommandOptions search;
};
int sweep_command(const CommonOptions& options, const SweepOptions& sweep);
// Writes the merged sweep.json and sweep.csv of a sweep's shards (their folders) into out.
int merge_command(const std::vector<std::string>& folders, const std::string& out);
int trace_command(const CommonOptions& options, double frequency, int cycles, const StateFiles& files = {});
// The zero-restitution model's settings (`pdem model zero-restitution`).
struct ModelOptions {
  std::optional<double> clearance;    // m; none: L_z minus pdem's settled bed
  std::int64_t measured_cycles = 1000;
  std::int64_t transient_cycles = 0;  // 0: automatic (30 free decay times 2M/C, at least 100 cycles)
};

int model_command(const CommonOptions& options, const std::string& model, const std::string& frequencies,
                  const ModelOptions& model_options);
int resonance_command(const CommonOptions& options, const ResonanceCommandOptions& resonance);
int demo_command(const std::string& out, int threads);
// `pdem bench`: Google Benchmark-format JSON of the scene's drive steps,
// list builds and settling (scene_bench.hpp), on stdout and in --out/bench.json.
int bench_command(const CommonOptions& options, double frequency, std::int64_t steps, int repetitions);

}  // namespace pdem::damper
