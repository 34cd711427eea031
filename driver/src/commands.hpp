#pragma once
// The pdem subcommands behind the CLI of DESIGN.md. Each returns the process
// exit code; bad input surfaces as SceneError or pdem::Error (exit 2).

#include <string>
#include <vector>

namespace pdem::damper {

struct CommonOptions {
  std::string scene_path;             // empty: the built-in defaults (the paper's optimum)
  std::vector<std::string> overrides;  // section.key=value
  std::string out;                    // output folder; empty: none written
  bool json = false;                  // one JSON document on stdout
  bool plot = false;                  // PNG plots (needs /usr/bin/python3 with matplotlib)
};

int run_command(const CommonOptions& options, double frequency);
int sweep_command(const CommonOptions& options, const std::string& frequencies, const std::vector<std::string>& grid,
                  int threads);
int trace_command(const CommonOptions& options, double frequency, int cycles);
int model_command(const CommonOptions& options, const std::string& model, const std::string& frequencies);
int demo_command(const std::string& out, int threads);

}  // namespace pdem::damper
