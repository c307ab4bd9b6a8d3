#pragma once
// Scalar reference for poses as translation + quaternion (t, q = w x y z), from the definitions
// g = (R(q), t) with Eigen's quaternion product and rotation; templated on the scalar.
#include <Eigen/Geometry>

#include "rigidbatch/reference/quat.hpp"
#include "rigidbatch/reference/se3.hpp"

namespace rigidbatch::reference {

template <class T>
struct TQ {
  Vec3<T> t;
  Vec4<T> q;  // w x y z
};

template <class T>
Vec3<T> tq_rotate(const Vec4<T>& q, const Vec3<T>& p) {
  return to_eigen(q).normalized() * p;
}

template <class T>
TQ<T> tq_compose(const TQ<T>& a, const TQ<T>& b) {
  return {tq_rotate(a.q, b.t) + a.t, quat_mul(a.q, b.q)};
}

template <class T>
TQ<T> tq_inverse(const TQ<T>& g) {
  const Vec4<T> qc = quat_conjugate(g.q);
  return {-tq_rotate(qc, g.t), qc};
}

template <class T>
TQ<T> tq_relative(const TQ<T>& a, const TQ<T>& b) {
  return tq_compose(tq_inverse(a), b);
}

// The SE(3) geodesic a exp(t log(a^{-1} b)) of se3_interpolate, with the rotation part of the log
// taken from the quaternion of a^{-1} b: its representative with w >= 0 (theta in [0, pi], the
// shorter screw motion); the translation parts are se3_log_translation and se3_exp_translation.
template <class T>
TQ<T> tq_interpolate(const TQ<T>& a, const TQ<T>& b, T t) {
  const TQ<T> rel = tq_relative(a, b);
  const Vec3<T> phi = quat_to_rotvec(rel.q);
  const Vec3<T> rho = se3_log_translation(phi, rel.t);
  const Vec3<T> phi_t = phi * t, rho_t = rho * t;
  return tq_compose(a, TQ<T>{se3_exp_translation(phi_t, rho_t), quat_from_rotvec(phi_t)});
}

template <class T>
Vec3<T> tq_transform_point(const TQ<T>& g, const Vec3<T>& p) {
  return tq_rotate(g.q, p) + g.t;
}

}  // namespace rigidbatch::reference
