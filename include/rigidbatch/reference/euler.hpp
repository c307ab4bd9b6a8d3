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

}  // namespace rigidbatch::reference
