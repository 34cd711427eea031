// SPDX-License-Identifier: MIT
#pragma once
// The resonance search (docs/physics.md, What is measured): f_r and z_r, the peak of a
// frequency response z(f), with as few evaluations as the scatter of z
// allows. A grid brackets the peak (widening the range where the peak lies at
// its edge); the bracket around the highest point is then halved, two new
// points at a time, until both its halves are within the frequency tolerance
// or its points can no longer be told apart within their uncertainties. f_r
// is the vertex of the parabola through the highest point and its
// neighbours, kept within the bracket; where the points agree within their
// scatter, the vertex of a weighted parabola through those that cannot be
// told from the highest (and one more each side), refined by pairs of
// points near it until its standard error is within the tolerance. z_r is
// z measured at f_r. The same
// search serves the DEM (points with scatter), the zero-restitution model and
// the analytic oscillator (exact points).

#include <cstddef>
#include <functional>
#include <vector>

namespace pdem::damper {

struct ResonanceSample {
  double f;      // Hz
  double z;      // the response, m
  double error;  // standard error of z, m (0 for an exact response)
};

// Evaluates the response at each of a batch of frequencies (in parallel if it likes).
using ResponseEvaluator = std::function<std::vector<ResonanceSample>(const std::vector<double>&)>;

struct ResonanceSettings {
  double f_low = 0, f_high = 0;  // Hz, the initial range
  double tolerance = 0.02;       // Hz
  int grid_points = 9;           // the bracketing grid
  int max_points = 80;           // evaluations in all, at most
  int range_extensions = 3;      // times the range may widen where the peak lies at its edge
  // Where the bracket's points agree within their scatter: rounds of two
  // more points near the fitted vertex while its standard error is above
  // the tolerance.
  int refinement_rounds = 3;
};

struct ResonanceResult {
  double f_r = 0, z_r = 0, z_r_error = 0;
  // Half the width of the final bracket, or where the search stopped on the
  // scatter the standard error of the fitted vertex, Hz.
  double f_r_uncertainty = 0;
  bool resolved = false;          // f_r_uncertainty <= tolerance
  bool noise_limited = false;     // the refinement stopped because the bracket's points agree within their scatter
  std::vector<ResonanceSample> points;  // every evaluation, in the order made
};

// Throws pdem::Error (invalid_argument) for a bad range or settings.
ResonanceResult find_resonance(const ResponseEvaluator& evaluate, const ResonanceSettings& settings);

}  // namespace pdem::damper
