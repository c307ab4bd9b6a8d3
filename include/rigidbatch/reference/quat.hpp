#pragma once
// Scalar reference for quaternions (w, x, y, z), written with Eigen from the textbook formulas.
// Templated on the scalar (float, double, long double); the tests' oracle, sharing no code with
// the batch kernels.
#include <Eigen/Geometry>
#include <cmath>

#include "rigidbatch/reference/so3.hpp"

namespace rigidbatch::reference {

template <class T> using Vec4 = Eigen::Matrix<T, 4, 1>;  // (w, x, y, z)

template <class T>
Eigen::Quaternion<T> to_eigen(const Vec4<T>& q) {
  return Eigen::Quaternion<T>(q(0), q(1), q(2), q(3));
}
template <class T>
Vec4<T> from_eigen(const Eigen::Quaternion<T>& q) {
  return Vec4<T>(q.w(), q.x(), q.y(), q.z());
}

template <class T>
Vec4<T> quat_mul(const Vec4<T>& p, const Vec4<T>& q) {
  return from_eigen<T>(to_eigen(p) * to_eigen(q));
}

template <class T>
Vec4<T> quat_conjugate(const Vec4<T>& q) {
  return from_eigen<T>(to_eigen(q).conjugate());
}

// Zero gives NaN (the batch API's documented choice; Eigen would return zero).
template <class T>
Vec4<T> quat_normalize(const Vec4<T>& q) {
  return q / q.norm();
}

// R(q / |q|).
template <class T>
Mat3<T> quat_to_rot3(const Vec4<T>& q) {
  return to_eigen<T>(q / q.norm()).toRotationMatrix();
}

// q p q* for q / |q|, as a quaternion sandwich.
template <class T>
Vec3<T> quat_rotate(const Vec4<T>& q, const Vec3<T>& p) {
  const Eigen::Quaternion<T> u = to_eigen<T>(q / q.norm());
  const Eigen::Quaternion<T> pq(T(0), p.x(), p.y(), p.z());
  return (u * pq * u.conjugate()).vec();
}

// Eigen's (Shoemake's) matrix-to-quaternion, then the sign that makes w >= 0.
template <class T>
Vec4<T> rot3_to_quat(const Mat3<T>& R) {
  Vec4<T> q = from_eigen<T>(Eigen::Quaternion<T>(R));
  if (q(0) < T(0)) q = -q;
  return q;
}

// (cos(t/2), phi sin(t/2)/t), with the series of sin(t/2)/t for small t.
template <class T>
Vec4<T> quat_from_rotvec(const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  const T t2 = phi.squaredNorm(), t = std::sqrt(t2);
  const T k = t < T(1e-4) ? T(0.5) - t2 / T(48) + t2 * t2 / T(3840) : sin(t / 2) / t;
  return Vec4<T>(cos(t / 2), k * phi.x(), k * phi.y(), k * phi.z());
}

// theta in [0, pi]: the representative with w >= 0, angle 2 atan2(|v|, w).
template <class T>
Vec3<T> quat_to_rotvec(const Vec4<T>& q0) {
  using std::atan2;
  Vec4<T> q = q0 / q0.norm();
  if (q(0) < T(0)) q = -q;
  const Vec3<T> v = q.template tail<3>();
  const T n = v.norm();
  if (n == T(0)) return Vec3<T>::Zero();
  return v * (T(2) * atan2(n, q(0)) / n);
}

// Along the arc from q0 to p as given (no choice of sign), from the textbook angle
// acos(q0 . p) for unit inputs; linear interpolation where the angle is 0.
template <class T>
Vec4<T> quat_slerp_arc(const Vec4<T>& q0, const Vec4<T>& p, T t) {
  using std::sin;
  // acos loses accuracy near 1; in long double its error stays far below float/double rounding.
  const T a = std::acos(std::max(T(-1), std::min(T(1), q0.dot(p))));
  if (a == T(0)) return (T(1) - t) * q0 + t * p;
  return (sin((T(1) - t) * a) * q0 + sin(t * a) * p) / sin(a);
}

// The shorter arc: towards q1 or -q1, whichever has q0 . (+-q1) >= 0.
template <class T>
Vec4<T> quat_slerp(const Vec4<T>& q0, const Vec4<T>& q1, T t) {
  return quat_slerp_arc<T>(q0, q0.dot(q1) < T(0) ? Vec4<T>(-q1) : q1, t);
}

}  // namespace rigidbatch::reference
