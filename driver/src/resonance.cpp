// SPDX-License-Identifier: MIT
#include "resonance.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pdem/error.hpp"

namespace pdem::damper {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(ErrorKind::invalid_argument, "resonance search: " + what);
}

// Two points differ beyond their scatter (two standard errors of the difference).
bool apart(const ResonanceSample& high, const ResonanceSample& low) {
  return high.z - low.z > 2.0 * std::hypot(high.error, low.error);
}

// The vertex of the parabola through three points around a maximum, kept
// within their span; the middle point where the three are not concave.
double parabola_vertex(const ResonanceSample& a, const ResonanceSample& b, const ResonanceSample& c) {
  const double p = (b.f - a.f) * (b.z - c.z), q = (b.f - c.f) * (b.z - a.z);
  const double denominator = p - q;
  if (!(denominator > 0.0)) return b.f;
  const double vertex = b.f - 0.5 * ((b.f - a.f) * p - (b.f - c.f) * q) / denominator;
  return std::clamp(vertex, a.f, c.f);
}

// The vertex of the weighted least-squares parabola through points (weights
// 1/error^2, no error taken below the points' median: a parabola is only
// the response near its top, and a flank point known far better than the
// top's would otherwise pin the fit's axis however far the top's points
// scatter, the tall box's case) and its standard error (the fit's
// covariance, scaled by the reduced chi-square where the points scatter
// more than their errors say, through the vertex's derivatives in the
// linear and quadratic coefficients; infinite where the vertex lies beyond
// the points, which it is clamped to); `concave` false where the fit opens
// upwards.
struct Vertex {
  double f = 0, error = std::numeric_limits<double>::infinity();
  bool concave = false;
};

Vertex fitted_vertex(const std::vector<ResonanceSample>& points, double centre) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  double floor = 0;  // an exact response still needs a finite weight
  for (const ResonanceSample& s : points) floor = std::max(floor, 1e-12 * std::fabs(s.z));
  std::vector<double> errors;
  for (const ResonanceSample& s : points) errors.push_back(s.error);
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2), errors.end());
  floor = std::max(floor, errors[errors.size() / 2]);
  auto weight = [&](const ResonanceSample& s) { return 1.0 / std::max(s.error * s.error, floor * floor + 1e-300); };
  for (const ResonanceSample& s : points) {
    const double x = s.f - centre, w = weight(s);
    const Eigen::Vector3d basis(1.0, x, x * x);
    normal += w * basis * basis.transpose();
    right += w * s.z * basis;
  }
  Vertex v;
  const Eigen::Vector3d c = normal.ldlt().solve(right);
  if (!(c[2] < 0.0)) return v;
  v.concave = true;
  const double vertex = centre - c[1] / (2.0 * c[2]);
  v.f = std::clamp(vertex, points.front().f, points.back().f);
  // A vertex beyond the points, or a fit with no residual left to judge it
  // by, has no standard error to state.
  if (vertex != v.f || points.size() <= 3) return v;
  double chi_square = 0;
  for (const ResonanceSample& s : points) {
    const double x = s.f - centre;
    chi_square += weight(s) * std::pow(s.z - (c[0] + c[1] * x + c[2] * x * x), 2);
  }
  const double scale = std::max(1.0, chi_square / static_cast<double>(points.size() - 3));
  const Eigen::Matrix3d covariance = scale * normal.inverse();
  const Eigen::Vector3d gradient(0.0, -1.0 / (2.0 * c[2]), c[1] / (2.0 * c[2] * c[2]));
  v.error = std::sqrt(std::max(0.0, gradient.dot(covariance * gradient)));
  return v;
}

}  // namespace

ResonanceResult find_resonance(const ResponseEvaluator& evaluate, const ResonanceSettings& settings) {
  require(std::isfinite(settings.f_low) && std::isfinite(settings.f_high) && settings.f_low > 0.0 &&
              settings.f_high > settings.f_low && settings.f_high <= 10000.0,
          "the range must satisfy 0 < low < high <= 10000 Hz");
  require(std::isfinite(settings.tolerance) && settings.tolerance > 0.0, "the frequency tolerance must be > 0 Hz");
  require(settings.grid_points >= 3 && settings.grid_points <= 10000, "the grid needs 3 to 10000 points");
  require(settings.max_points > settings.grid_points && settings.max_points <= 100000,
          "the evaluations allowed must exceed the grid's points (and be at most 100000)");
  require(settings.range_extensions >= 0 && settings.range_extensions <= 100, "range extensions must be in [0, 100]");

  ResonanceResult r;
  std::vector<ResonanceSample> sorted;
  auto add = [&](const std::vector<double>& f) {
    const std::vector<ResonanceSample> samples = evaluate(f);
    require(samples.size() == f.size(), "the evaluator returned a wrong number of points");
    for (const ResonanceSample& s : samples) {
      require(std::isfinite(s.z) && std::isfinite(s.error) && s.error >= 0.0,
              "a response at f = " + std::to_string(s.f) + " Hz is not finite");
      r.points.push_back(s);
      sorted.push_back(s);
    }
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.f < b.f; });
  };
  auto budget_left = [&]() { return settings.max_points - static_cast<int>(r.points.size()); };

  double low = settings.f_low, high = settings.f_high;
  const double spacing = (high - low) / (settings.grid_points - 1);
  std::vector<double> grid;
  for (int k = 0; k < settings.grid_points; ++k) grid.push_back(low + k * spacing);
  add(grid);

  std::size_t k = 0;
  int extensions = 0;
  for (;;) {
    k = static_cast<std::size_t>(std::max_element(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
                                   return a.z < b.z;
                                 }) - sorted.begin());
    const bool at_low_edge = k == 0, at_high_edge = k + 1 == sorted.size();
    if (at_low_edge || at_high_edge) {
      // The peak may lie beyond the range: widen it by half, at the grid's spacing.
      const int count = std::max(1, (settings.grid_points - 1) / 2);
      if (extensions == settings.range_extensions || budget_left() < count) break;
      std::vector<double> more;
      for (int j = 1; j <= count; ++j) {
        const double f = at_low_edge ? low - j * spacing : high + j * spacing;
        if (f > 0.0 && f <= 10000.0) more.push_back(f);
      }
      if (more.empty()) break;
      ++extensions;
      low = std::min(low, *std::min_element(more.begin(), more.end()));
      high = std::max(high, *std::max_element(more.begin(), more.end()));
      add(more);
      continue;
    }
    const ResonanceSample &left = sorted[k - 1], &peak = sorted[k], &right = sorted[k + 1];
    if (std::max(peak.f - left.f, right.f - peak.f) <= settings.tolerance) break;
    if (!apart(peak, left) && !apart(peak, right) && peak.error > 0.0) {
      r.noise_limited = true;
      break;
    }
    std::vector<double> halves;
    if (peak.f - left.f > settings.tolerance) halves.push_back(0.5 * (left.f + peak.f));
    if (right.f - peak.f > settings.tolerance) halves.push_back(0.5 * (peak.f + right.f));
    if (budget_left() < static_cast<int>(halves.size()) + 1) break;
    add(halves);
  }

  const bool interior = k > 0 && k + 1 < sorted.size();
  if (!interior) {
    r.f_r = sorted[k].f;
    r.f_r_uncertainty = std::numeric_limits<double>::infinity();
  } else if (r.noise_limited) {
    // The points that cannot be told from the highest, and one more on each
    // side, carry a weighted parabola; its vertex's standard error is f_r's
    // uncertainty. Where that is above the tolerance, pairs of points are
    // added at the vertex plus and minus half the fit's half span, which
    // pin its slope, until it is within it or the rounds or the budget run out.
    double indistinct_span = 0;  // half the span of the points that cannot be told from the highest
    auto fit_window = [&]() {
      const std::size_t peak = static_cast<std::size_t>(
          std::max_element(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.z < b.z; }) -
          sorted.begin());
      std::size_t first = peak, last = peak;
      while (first > 0 && !apart(sorted[peak], sorted[first - 1])) --first;
      while (last + 1 < sorted.size() && !apart(sorted[peak], sorted[last + 1])) ++last;
      indistinct_span = 0.5 * (sorted[last].f - sorted[first].f);
      return std::vector<ResonanceSample>(
          sorted.begin() + static_cast<std::ptrdiff_t>(first > 0 ? first - 1 : first),
          sorted.begin() + static_cast<std::ptrdiff_t>(std::min(last + 2, sorted.size())));
    };
    std::vector<ResonanceSample> window = fit_window();
    Vertex vertex = fitted_vertex(window, sorted[k].f);
    for (int round = 0; round < settings.refinement_rounds && vertex.concave && vertex.error > settings.tolerance &&
                        budget_left() >= 3;
         ++round) {
      const double half = 0.25 * (window.back().f - window.front().f);
      std::vector<double> more;
      for (const double f : {vertex.f - half, vertex.f + half})
        if (f > window.front().f && f < window.back().f) more.push_back(f);
      if (more.empty()) break;
      add(more);
      window = fit_window();
      const auto top = std::max_element(window.begin(), window.end(), [](const auto& a, const auto& b) { return a.z < b.z; });
      vertex = fitted_vertex(window, top->f);
    }
    const auto top = std::max_element(window.begin(), window.end(), [](const auto& a, const auto& b) { return a.z < b.z; });
    r.f_r = vertex.concave ? vertex.f : top->f;
    // Without a concave fit with a stated error, the half span of the
    // points that cannot be told from the highest, at least half the tolerance.
    r.f_r_uncertainty = vertex.concave && std::isfinite(vertex.error) ? vertex.error
                                                                       : std::max(indistinct_span, 0.5 * settings.tolerance);
  } else {
    r.f_r = parabola_vertex(sorted[k - 1], sorted[k], sorted[k + 1]);
    r.f_r_uncertainty = std::max(sorted[k].f - sorted[k - 1].f, sorted[k + 1].f - sorted[k].f);
  }
  r.resolved = r.f_r_uncertainty <= settings.tolerance;

  // z_r is measured at f_r, unless a point already stands there.
  const auto nearest = std::min_element(sorted.begin(), sorted.end(), [&](const auto& a, const auto& b) {
    return std::fabs(a.f - r.f_r) < std::fabs(b.f - r.f_r);
  });
  if (std::fabs(nearest->f - r.f_r) <= 1e-9 * r.f_r) {
    r.z_r = nearest->z, r.z_r_error = nearest->error;
  } else {
    add({r.f_r});
    r.z_r = r.points.back().z, r.z_r_error = r.points.back().error;
  }
  return r;
}

}  // namespace pdem::damper
