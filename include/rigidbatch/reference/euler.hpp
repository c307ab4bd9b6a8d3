#pragma once
// Scalar reference for Euler angles, from the entries of the rotation matrix:
//   xyz: R = Rx(phi) Ry(theta) Rz(psi),    angles (phi, theta, psi)
//   zyx: R = Rz(alpha) Ry(beta) Rx(gamma), angles (alpha, beta, gamma)
// Returned ranges: outer angles in [-pi, pi], middle in [-pi/2, pi/2]; at exact gimbal lock the
// last angle is 0. The tests' oracle; shares no code with the batch kernels.
#include <Eigen/Geometry>
#include <cmath>

#include "rigidbatch/reference/quat.hpp"
#include "rigidbatch/reference/so3.hpp"

namespace rigidbatch::reference {

template <class T>
Mat3<T> rot_x(T a) { return Eigen::AngleAxis<T>(a, Vec3<T>::UnitX()).toRotationMatrix(); }
template <class T>
Mat3<T> rot_y(T a) { return Eigen::AngleAxis<T>(a, Vec3<T>::UnitY()).toRotationMatrix(); }
template <class T>
Mat3<T> rot_z(T a) { return Eigen::AngleAxis<T>(a, Vec3<T>::UnitZ()).toRotationMatrix(); }

template <class T>
Mat3<T> euler_xyz_to_rot3(const Vec3<T>& e) { return rot_x(e(0)) * rot_y(e(1)) * rot_z(e(2)); }
template <class T>
Mat3<T> euler_zyx_to_rot3(const Vec3<T>& e) { return rot_z(e(0)) * rot_y(e(1)) * rot_x(e(2)); }

template <class T>
Vec4<T> euler_xyz_to_quat(const Vec3<T>& e) {
  using Q = Eigen::Quaternion<T>;
  return from_eigen<T>(Q(Eigen::AngleAxis<T>(e(0), Vec3<T>::UnitX())) * Q(Eigen::AngleAxis<T>(e(1), Vec3<T>::UnitY())) *
                       Q(Eigen::AngleAxis<T>(e(2), Vec3<T>::UnitZ())));
}
template <class T>
Vec4<T> euler_zyx_to_quat(const Vec3<T>& e) {
  using Q = Eigen::Quaternion<T>;
  return from_eigen<T>(Q(Eigen::AngleAxis<T>(e(0), Vec3<T>::UnitZ())) * Q(Eigen::AngleAxis<T>(e(1), Vec3<T>::UnitY())) *
                       Q(Eigen::AngleAxis<T>(e(2), Vec3<T>::UnitX())));
}

// xyz from the entries: r02 = sin(theta), (r00, -r01) = cos(theta) (cos, sin)(psi),
// (r22, -r12) = cos(theta) (cos, sin)(phi). At lock (r00 = r01 = 0): psi = 0, and then
// (r11, r21) = (cos, sin)(phi).
template <class T>
Vec3<T> rot3_to_euler_xyz(const Mat3<T>& R) {
  using std::atan2;
  const T c = std::hypot(R(0, 0), R(0, 1));
  if (c == T(0)) return Vec3<T>(atan2(R(2, 1), R(1, 1)), atan2(R(0, 2), c), T(0));
  return Vec3<T>(atan2(-R(1, 2), R(2, 2)), atan2(R(0, 2), c), atan2(-R(0, 1), R(0, 0)));
}

// zyx: r20 = -sin(beta), (r22, r21) = cos(beta) (cos, sin)(gamma), (r00, r10) = cos(beta)
// (cos, sin)(alpha). At lock (r21 = r22 = 0): gamma = 0, and (r11, -r01) = (cos, sin)(alpha).
template <class T>
Vec3<T> rot3_to_euler_zyx(const Mat3<T>& R) {
  using std::atan2;
  const T c = std::hypot(R(2, 1), R(2, 2));
  if (c == T(0)) return Vec3<T>(atan2(-R(0, 1), R(1, 1)), atan2(-R(2, 0), c), T(0));
  return Vec3<T>(atan2(R(1, 0), R(0, 0)), atan2(-R(2, 0), c), atan2(R(2, 1), R(2, 2)));
}

// The entries of |q|^2 R(q) that the angle formulas above need, each written as a sum of two
// products with one small factor near gimbal lock (e.g. r00 = (w - y)(w + y) + (x - z)(x + z)),
// so the near-lock entries keep their relative accuracy; then the same atan2 formulas.
template <class T>
Vec3<T> quat_to_euler_xyz(const Vec4<T>& q) {
  using std::atan2;
  const T w = q(0), x = q(1), y = q(2), z = q(3);
  const T a = w - y, b = x - z, A = w + y, B = x + z;
  const T r00 = a * A + b * B, r01 = b * A - a * B, r12 = -(a * B + b * A), r22 = a * A - b * B;
  const T r02 = 2 * (x * z + w * y);
  const T c = std::hypot(r00, r01);
  if (c == T(0)) {
    const T r11 = w * w - x * x + y * y - z * z, r21 = 2 * (y * z + w * x);
    return Vec3<T>(atan2(r21, r11), atan2(r02, c), T(0));
  }
  return Vec3<T>(atan2(-r12, r22), atan2(r02, c), atan2(-r01, r00));
}

template <class T>
Vec3<T> quat_to_euler_zyx(const Vec4<T>& q) {
  using std::atan2;
  const T w = q(0), x = q(1), y = q(2), z = q(3);
  const T a = w - y, b = z + x, A = w + y, B = z - x;
  const T r21 = b * A - a * B, r22 = a * A + b * B, r00 = a * A - b * B, r10 = b * A + a * B;
  const T r20 = 2 * (x * z - w * y);
  const T c = std::hypot(r21, r22);
  if (c == T(0)) {
    const T r11 = w * w - x * x + y * y - z * z, r01 = 2 * (x * y - w * z);
    return Vec3<T>(atan2(-r01, r11), atan2(-r20, c), T(0));
  }
  return Vec3<T>(atan2(r10, r00), atan2(-r20, c), atan2(r21, r22));
}

// ---- any axis sequence ---------------------------------------------------------------------
// R = R_a1(t1) R_a2(t2) R_a3(t3) (axes 0, 1, 2 = x, y, z; rigidbatch/euler_sequences.hpp). With
// i = a1, j = a2, k the third axis and eps = +1 if (i, j, k) is cyclic, -1 if not, the entries
// the angles come from are
//   Tait-Bryan (a3 = k): R_ik = eps s2, (R_ii, -eps R_ij) = c2 (c3, s3), (R_kk, -eps R_jk) = c2 (c1, s1)
//   proper (a3 = i):     R_ii = c2, (eps R_ik, R_ij) = s2 (c3, s3), (-eps R_ki, R_ji) = s2 (c1, s1)
// and at lock (the pair holding t3 zero) t3 = 0, where in both (R_jj, eps R_kj) = (c1, s1).
// Returned ranges: outer angles in [-pi, pi], middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi].

template <class T>
Vec3<T> unit_axis(int a) { return a == 0 ? Vec3<T>::UnitX() : a == 1 ? Vec3<T>::UnitY() : Vec3<T>::UnitZ(); }

template <int A1, int A2, int A3, class T>
Mat3<T> euler_axes_to_rot3(const Vec3<T>& e) {
  static_assert(A1 != A2 && A2 != A3, "consecutive axes must differ");
  using AA = Eigen::AngleAxis<T>;
  return (AA(e(0), unit_axis<T>(A1)) * AA(e(1), unit_axis<T>(A2)) * AA(e(2), unit_axis<T>(A3))).toRotationMatrix();
}

template <int A1, int A2, int A3, class T>
Vec4<T> euler_axes_to_quat(const Vec3<T>& e) {
  static_assert(A1 != A2 && A2 != A3, "consecutive axes must differ");
  using Q = Eigen::Quaternion<T>;
  return from_eigen<T>(Q(Eigen::AngleAxis<T>(e(0), unit_axis<T>(A1))) * Q(Eigen::AngleAxis<T>(e(1), unit_axis<T>(A2))) *
                       Q(Eigen::AngleAxis<T>(e(2), unit_axis<T>(A3))));
}

namespace euler_detail {
constexpr int third_axis(int i, int j) { return 3 - i - j; }
constexpr int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }
}  // namespace euler_detail

template <int A1, int A2, int A3, class T>
Vec3<T> rot3_to_euler_axes(const Mat3<T>& R) {
  using std::atan2;
  constexpr int i = A1, j = A2, k = euler_detail::third_axis(A1, A2);
  const T eps = T(euler_detail::parity(A1, A2));
  if constexpr (A3 != A1) {
    const T c = std::hypot(R(i, i), R(i, j));
    const T middle = atan2(eps * R(i, k), c);
    if (c == T(0)) return Vec3<T>(atan2(eps * R(k, j), R(j, j)), middle, T(0));
    return Vec3<T>(atan2(-eps * R(j, k), R(k, k)), middle, atan2(-eps * R(i, j), R(i, i)));
  } else {
    const T s = std::hypot(R(i, j), R(i, k));
    const T middle = atan2(s, R(i, i));
    if (s == T(0)) return Vec3<T>(atan2(eps * R(k, j), R(j, j)), middle, T(0));
    return Vec3<T>(atan2(R(j, i), -eps * R(k, i)), middle, atan2(R(i, j), eps * R(i, k)));
  }
}

// From q through the entries of |q|^2 X, X the matrix of the sequence carried to x-y-z or x-y-x
// (X_ab = s_a s_b R_{p(a) p(b)} with p = (i, j, k), s = (1, 1, eps), the quaternion of X being
// (w, q_i, q_j, eps q_k)), each entry written so that it keeps its relative accuracy where it is
// small next to lock: for Tait-Bryan the ones holding c2 as products of the pairs
// (w -+ y, x -+ z), one of which vanishes at lock (as quat_to_euler_xyz above); for proper Euler
// the ones holding s2 or c2 as products with one factor from (y, z) (which carry s2) or (w, x)
// (which carry c2).
template <int A1, int A2, int A3, class T>
Vec3<T> quat_to_euler_axes(const Vec4<T>& q) {
  using std::atan2;
  constexpr int i = A1, j = A2, k = euler_detail::third_axis(A1, A2);
  const T eps = T(euler_detail::parity(A1, A2));
  const T w = q(0), x = q(1 + i), y = q(1 + j), z = eps * q(1 + k);
  const T X11 = w * w - x * x + y * y - z * z, X21 = 2 * (y * z + w * x);
  if constexpr (A3 != A1) {
    const T a = w - y, b = x - z, A = w + y, B = x + z;
    const T X00 = a * A + b * B, X01 = b * A - a * B, X12 = -(a * B + b * A), X22 = a * A - b * B;
    const T X02 = 2 * (x * z + w * y);
    const T c = std::hypot(X00, X01);
    if (c == T(0)) return Vec3<T>(atan2(X21, X11), atan2(X02, c), T(0));
    return Vec3<T>(atan2(-X12, X22), atan2(X02, c), eps * atan2(-X01, X00));
  } else {
    const T X00 = (w * w + x * x) - (y * y + z * z);
    const T X01 = 2 * (x * y - w * z), X02 = 2 * (x * z + w * y), X10 = 2 * (x * y + w * z), X20 = 2 * (x * z - w * y);
    const T s = std::hypot(X01, X02);
    if (s == T(0)) return Vec3<T>(atan2(X21, X11), atan2(s, X00), T(0));
    return Vec3<T>(atan2(X10, -X20), atan2(s, X00), atan2(X01, X02));
  }
}

}  // namespace rigidbatch::reference
