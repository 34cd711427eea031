// SPDX-License-Identifier: MIT
#pragma once
// The first zero of a smooth gap function g(tau) on (0, length], found so
// that none is missed between samples: an interval is passed over only when
// g is proven positive on all of it, from a bound on |g''| (the chord minus
// B2 h^2 / 8 bounds g from below) or, on the first interval of a phase that
// starts in contact (g(0) = g'(0) = 0), from g'' >= 0 shown by Taylor's
// theorem with a bound on |g''''|. Every other interval is halved, left half
// first, down to the time resolution; the event is the first sample at
// which g <= 0. The zero-restitution model locates its impacts and
// separations with it.

#include <algorithm>
#include <optional>

namespace pdem::damper {

// g and its first three derivatives at one tau.
struct GapSample {
  double value, first, second, third;
};

struct GapBounds {
  double second;  // |g''| <= second on the whole phase
  double fourth;  // |g''''| <= fourth on the whole phase
  bool starts_in_contact;  // g(0) = 0 and g'(0) = 0 exactly (a separation or a plastic impact that does not stick)
};

namespace detail {

template <class Gap>
std::optional<double> first_zero_in(const Gap& gap, const GapBounds& bounds, const GapSample& start, double left,
                                    double right, double g_left, double g_right, double resolution) {
  const double width = right - left;
  if (g_left > 0.0 && g_right > 0.0 && std::min(g_left, g_right) > 0.125 * bounds.second * width * width)
    return std::nullopt;
  if (left == 0.0 && bounds.starts_in_contact && start.second >= 0.0 &&
      start.second + start.third * right - 0.5 * bounds.fourth * right * right > 0.0 && g_right > 0.0)
    return std::nullopt;
  if (width <= resolution) {
    if (g_right <= 0.0) return right;
    return std::nullopt;  // a graze shorter than the resolution that does not cross
  }
  const double middle = 0.5 * (left + right);
  const double g_middle = gap(middle).value;
  if (auto found = first_zero_in(gap, bounds, start, left, middle, g_left, g_middle, resolution)) return found;
  return first_zero_in(gap, bounds, start, middle, right, g_middle, g_right, resolution);
}

}  // namespace detail

// The first tau in (0, length] where g(tau) <= 0, or none; `gap(tau)`
// returns a GapSample. `chunk` is the scan's first interval width.
template <class Gap>
std::optional<double> first_zero(const Gap& gap, const GapBounds& bounds, double length, double chunk,
                                 double resolution) {
  const GapSample start = gap(0.0);
  double left = 0.0, g_left = bounds.starts_in_contact ? 0.0 : start.value;
  while (left < length) {
    const double right = std::min(length, left + chunk);
    const double g_right = gap(right).value;
    if (auto found = detail::first_zero_in(gap, bounds, start, left, right, g_left, g_right, resolution)) return found;
    left = right, g_left = g_right;
  }
  return std::nullopt;
}

}  // namespace pdem::damper
