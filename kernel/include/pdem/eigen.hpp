// SPDX-License-Identifier: MIT
#pragma once
// Eigen views of the whole-array state (system.hpp: "Every grain's state at
// once"), for C++ hosts that keep their grains in Eigen arrays: a vector
// quantity is an N x 3 row-major matrix (pdem::Rows3), a scalar one an
// Eigen::VectorXd, both in id order. Header only: include it where Eigen is
// available (pdem's own build does not need it).
//
// An argument is an Eigen::Ref, so a Rows3, an Eigen::Map of a host's
// array or a block of whole rows all bind to it; where its rows are not
// contiguous (a block of columns of a wider matrix), the values go
// through one temporary copy.

#include <Eigen/Core>
#include <span>

#include "pdem/system.hpp"

namespace pdem {

using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

namespace eigen_detail {

// Calls get(span) into `out`, through a temporary where out's rows are not side by side.
template <class Get>
void read_rows(Eigen::Ref<Rows3> out, Get&& get) {
  if (out.outerStride() == 3) {
    get(std::span<double>(out.data(), static_cast<std::size_t>(out.size())));
    return;
  }
  Rows3 copy(out.rows(), 3);
  get(std::span<double>(copy.data(), static_cast<std::size_t>(copy.size())));
  out = copy;
}

template <class Set>
void write_rows(const Eigen::Ref<const Rows3>& in, Set&& set) {
  if (in.outerStride() == 3) {
    set(std::span<const double>(in.data(), static_cast<std::size_t>(in.size())));
    return;
  }
  const Rows3 copy = in;
  set(std::span<const double>(copy.data(), static_cast<std::size_t>(copy.size())));
}

}  // namespace eigen_detail

// Into a host's matrix, which must have size() rows (else a pdem::Error, as the span calls).
inline void get_positions(const System& s, Eigen::Ref<Rows3> out) {
  eigen_detail::read_rows(out, [&](std::span<double> a) { s.get_positions(a); });
}
inline void get_velocities(const System& s, Eigen::Ref<Rows3> out) {
  eigen_detail::read_rows(out, [&](std::span<double> a) { s.get_velocities(a); });
}
inline void get_angular_velocities(const System& s, Eigen::Ref<Rows3> out) {
  eigen_detail::read_rows(out, [&](std::span<double> a) { s.get_angular_velocities(a); });
}
inline void get_forces(System& s, Eigen::Ref<Rows3> out) {
  eigen_detail::read_rows(out, [&](std::span<double> a) { s.get_forces(a); });
}
inline void get_torques(System& s, Eigen::Ref<Rows3> out) {
  eigen_detail::read_rows(out, [&](std::span<double> a) { s.get_torques(a); });
}
inline void set_positions(System& s, const Eigen::Ref<const Rows3>& in) {
  eigen_detail::write_rows(in, [&](std::span<const double> a) { s.set_positions(a); });
}
inline void set_velocities(System& s, const Eigen::Ref<const Rows3>& in) {
  eigen_detail::write_rows(in, [&](std::span<const double> a) { s.set_velocities(a); });
}
inline void set_angular_velocities(System& s, const Eigen::Ref<const Rows3>& in) {
  eigen_detail::write_rows(in, [&](std::span<const double> a) { s.set_angular_velocities(a); });
}

// New matrices of the current state.
inline Rows3 positions(const System& s) {
  Rows3 x(static_cast<Eigen::Index>(s.size()), 3);
  get_positions(s, x);
  return x;
}
inline Rows3 velocities(const System& s) {
  Rows3 v(static_cast<Eigen::Index>(s.size()), 3);
  get_velocities(s, v);
  return v;
}
inline Rows3 forces(System& s) {
  Rows3 f(static_cast<Eigen::Index>(s.size()), 3);
  get_forces(s, f);
  return f;
}
inline Eigen::VectorXd radii(const System& s) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(s.size()));
  s.get_radii({r.data(), static_cast<std::size_t>(r.size())});
  return r;
}
inline Eigen::VectorXd masses(const System& s) {
  Eigen::VectorXd m(static_cast<Eigen::Index>(s.size()));
  s.get_masses({m.data(), static_cast<std::size_t>(m.size())});
  return m;
}

}  // namespace pdem
