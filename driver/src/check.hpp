// SPDX-License-Identifier: MIT
#pragma once
// `pdem check REF.json`: the energy-balance regression check. It reruns the
// scene and the points a pdem run or sweep result records (meta.scene_resolved,
// and each sweep point's case keys) and compares every measured field with the
// reference within a tolerance derived from the two results' own
// uncertainties (docs/output.md, "pdem check").

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "measurement.hpp"
#include "scene.hpp"

namespace pdem::damper {

struct FieldCheck {
  std::size_t point = 0;  // the point's index in the reference
  std::string field;
  double reference = 0, rerun = 0;
  double tolerance = 0;  // |rerun - reference| allowed
  bool passed = false;
};

// The scene a pdem result ran: the defaults, then every key of
// meta.scene_resolved. Throws SceneError if the document has none, lacks
// one of its sections, or a value is refused.
Scene scene_of_result(const nlohmann::json& meta);

// The comparison of one point's fields: z_amp within three combined
// standard errors (each at least half of run.tolerance times z_amp, as the
// resonance search takes them), each energy per cycle within three combined
// uncertainties of half of run.tolerance of it plus the point's stored
// energy change per cycle, the ledger's closure (ledger_residual_ratio) no
// worse than twice the reference's (or 1e-9), and the time step, frequency
// and convergence the same.
std::vector<FieldCheck> compare_points(std::size_t index, const PointResult& reference, const PointResult& rerun,
                                       double tolerance);

struct CheckOptions {
  std::string reference;            // the result: a run.json or sweep.json
  std::vector<std::size_t> points;  // the points to rerun, by index; empty: all
  int threads = 0;                  // points in parallel (0: all cores)
  bool json = false;
};

struct CheckReport {
  std::string reference;   // the result's path
  std::size_t points = 0;  // the points rerun
  std::vector<FieldCheck> checks;
  std::size_t failed = 0;  // the checks that did not pass
};

// Reruns the chosen points of the reference and compares them (progress on
// stderr); a reference that is not a pdem result is a SceneError.
CheckReport check_reference(const CheckOptions& options);

// The report as `pdem check --json` prints it: reference, checks, failed.
nlohmann::json check_json(const CheckReport& report);

// Prints the table (or with json a document) and returns 0 when every field
// of every point agrees, 1 otherwise; a reference that is not a pdem result
// is a SceneError (exit 2).
int check_command(const CheckOptions& options);

}  // namespace pdem::damper
