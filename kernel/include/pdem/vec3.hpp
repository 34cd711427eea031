// SPDX-License-Identifier: MIT
#pragma once
// A three-vector over any arithmetic type (double today; a SIMD register type
// in the vectorised kernel), so the contact law is written once for both.

namespace pdem {

template <class Real>
struct Vec3 {
  Real x, y, z;
};

template <class Real>
inline Vec3<Real> operator+(const Vec3<Real>& a, const Vec3<Real>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class Real>
inline Vec3<Real> operator-(const Vec3<Real>& a, const Vec3<Real>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class Real>
inline Vec3<Real> operator-(const Vec3<Real>& a) { return {-a.x, -a.y, -a.z}; }
template <class Real>
inline Vec3<Real> operator*(const Real& s, const Vec3<Real>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class Real>
inline Real dot(const Vec3<Real>& a, const Vec3<Real>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class Real>
inline Vec3<Real> cross(const Vec3<Real>& a, const Vec3<Real>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace pdem
