// SPDX-License-Identifier: MIT
#pragma once
// The empty enclosure as a base-excited one-degree-of-freedom oscillator
// (docs/paper.md, The reference models): exact amplitude ratio z_max / A.

#include <cmath>
#include <numbers>

namespace pdem::damper {

inline double sdof_amplitude_ratio(double mass, double spring, double dashpot, double frequency) {
  const double w = 2.0 * std::numbers::pi * frequency;
  const double cw = dashpot * w;
  const double detuning = spring - mass * w * w;
  return std::sqrt((spring * spring + cw * cw) / (detuning * detuning + cw * cw));
}

// Undamped natural frequency sqrt(K/M) / (2 pi), Hz.
inline double sdof_natural_frequency(double mass, double spring) {
  return std::sqrt(spring / mass) / (2.0 * std::numbers::pi);
}

}  // namespace pdem::damper
