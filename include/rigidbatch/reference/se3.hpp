#pragma once
// Scalar reference for SE(3): twists, poses, adjoints and wrenches, from chapter 2 of Murray, Li &
// Sastry with the errata of DESIGN.md §6. Written for clarity, templated on the scalar (float,
// double, long double); the tests use it as the oracle for every batch kernel, so it shares no
// code with them. Poses are (R, p) with g q = R q + p; twists xi = (v, w); wrenches F = (f, tau).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross
#include <Eigen/LU>
#include <cmath>

#include "rigidbatch/reference/so3.hpp"

namespace rigidbatch::reference {

template <class T> using Vec6 = Eigen::Matrix<T, 6, 1>;
template <class T> using Mat6 = Eigen::Matrix<T, 6, 6>;
template <class T> using Mat4 = Eigen::Matrix<T, 4, 4>;

template <class T>
struct Pose {
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = Vec3<T>::Zero();
};

template <class T>
Mat4<T> homogeneous(const Pose<T>& g) {
  Mat4<T> H = Mat4<T>::Identity();
  H.template block<3, 3>(0, 0) = g.R;
  H.template block<3, 1>(0, 3) = g.p;
  return H;
}

// Below this angle the closed forms divide small differences by powers of theta; their series
// (exact to long double well past this point) take over.
template <class T>
constexpr T se3_series_angle() {
  return T(1e-2);
}

// The translation of exp(xi theta) for the twist coordinates (rho, phi), theta = |phi|. For
// theta > 0 this is the notes' Property 6 with |w| = 1 (erratum: p = (I - e^{w theta})(w x v) +
// w w^T v theta, where w = phi / theta and v = rho / theta); for phi = 0 it is rho (a pure
// translation). For small theta, p = J rho with the series of J = I + b hat(phi) + c hat(phi)^2.
template <class T>
Vec3<T> se3_exp_translation(const Vec3<T>& phi, const Vec3<T>& rho) {
  const T theta = phi.norm();
  if (theta == T(0)) return rho;
  if (theta < se3_series_angle<T>()) {
    const T t2 = theta * theta;
    const T b = T(1) / T(2) - t2 / T(24) + t2 * t2 / T(720) - t2 * t2 * t2 / T(40320);
    const T c = T(1) / T(6) - t2 / T(120) + t2 * t2 / T(5040) - t2 * t2 * t2 / T(362880);
    const Mat3<T> W = hat(phi);
    return (Mat3<T>::Identity() + b * W + c * W * W) * rho;
  }
  const Vec3<T> w = phi / theta, v = rho / theta;
  return (Mat3<T>::Identity() - so3_exp(phi)) * w.cross(v) + w * w.dot(v) * theta;
}

// exp of the twist coordinates xi theta = (rho, phi): (so3_exp(phi), se3_exp_translation).
template <class T>
Pose<T> se3_exp(const Vec6<T>& xi) {
  const Vec3<T> rho = xi.template head<3>(), phi = xi.template tail<3>();
  Pose<T> g;
  g.R = so3_exp(phi);
  g.p = se3_exp_translation(phi, rho);
  return g;
}

// rho of the log, given its rotation part phi (theta = |phi| in [0, pi]): v solves A v = p with
// A = (I - e^{w theta}) hat(w) + w w^T theta (the notes' Property 7), and rho = v theta. For small
// theta, rho = J^{-1} p with the series of J^{-1} = I - hat(phi)/2 + d hat(phi)^2.
// A is formed from e^{w theta} = so3_exp(phi), not from a given R: an R that is orthonormal only
// up to rounding (delta) would put an error delta / theta into I - R, and so into rho.
template <class T>
Vec3<T> se3_log_translation(const Vec3<T>& phi, const Vec3<T>& p) {
  const T theta = phi.norm();
  if (theta == T(0)) return p;
  if (theta < se3_series_angle<T>()) {
    const T t2 = theta * theta;
    const T d = T(1) / T(12) + t2 / T(720) + t2 * t2 / T(30240) + t2 * t2 * t2 / T(1209600);
    const Mat3<T> W = hat(phi);
    return (Mat3<T>::Identity() - W / T(2) + d * W * W) * p;
  }
  const Vec3<T> w = phi / theta;
  const Mat3<T> A = (Mat3<T>::Identity() - so3_exp(phi)) * hat(w) + w * w.transpose() * theta;
  return A.partialPivLu().solve(p) * theta;
}

// log with theta in [0, pi]: phi = so3_log(R), rho = se3_log_translation(phi, p).
template <class T>
Vec6<T> se3_log(const Pose<T>& g) {
  const Vec3<T> phi = so3_log(g.R);
  const Vec3<T> rho = se3_log_translation(phi, g.p);
  Vec6<T> xi;
  // Element by element: GCC 12 warns (array-bounds) on Eigen's packet copy of a Vec3<float> here.
  for (int k = 0; k < 3; ++k) xi(k) = rho(k), xi(3 + k) = phi(k);
  return xi;
}

template <class T>
Pose<T> se3_compose(const Pose<T>& a, const Pose<T>& b) {
  return {a.R * b.R, a.R * b.p + a.p};
}

// g^{-1} = (R^T, -R^T p).
template <class T>
Pose<T> se3_inverse(const Pose<T>& g) {
  return {g.R.transpose(), -(g.R.transpose() * g.p)};
}

template <class T>
Pose<T> se3_relative(const Pose<T>& a, const Pose<T>& b) {
  return se3_compose(se3_inverse(a), b);
}

// The geodesic a exp(t log(a^{-1} b)): a at t = 0, b at t = 1.
template <class T>
Pose<T> se3_interpolate(const Pose<T>& a, const Pose<T>& b, T t) {
  const Vec6<T> xi = se3_log(se3_relative(a, b));
  return se3_compose(a, se3_exp<T>(xi * t));
}

template <class T>
Vec3<T> se3_transform_point(const Pose<T>& g, const Vec3<T>& q) {
  return g.R * q + g.p;
}

// Ad_g = [[R, hat(p) R], [0, R]].
template <class T>
Mat6<T> se3_adjoint(const Pose<T>& g) {
  Mat6<T> A = Mat6<T>::Zero();
  A.template block<3, 3>(0, 0) = g.R;
  A.template block<3, 3>(0, 3) = hat(g.p) * g.R;
  A.template block<3, 3>(3, 3) = g.R;
  return A;
}

template <class T>
Vec6<T> se3_adjoint_apply(const Pose<T>& g, const Vec6<T>& xi) {
  return se3_adjoint(g) * xi;
}

// Ad_{g^{-1}} = [[R^T, -R^T hat(p)], [0, R^T]] (erratum of DESIGN.md §6).
template <class T>
Vec6<T> se3_adjoint_inverse_apply(const Pose<T>& g, const Vec6<T>& xi) {
  Mat6<T> A = Mat6<T>::Zero();
  A.template block<3, 3>(0, 0) = g.R.transpose();
  A.template block<3, 3>(0, 3) = -g.R.transpose() * hat(g.p);
  A.template block<3, 3>(3, 3) = g.R.transpose();
  return A * xi;
}

// Ad_g^T F: the wrench F_b at frame b seen at frame c, F_c = Ad_{g_bc}^T F_b.
template <class T>
Vec6<T> se3_coadjoint_apply(const Pose<T>& g, const Vec6<T>& F) {
  return se3_adjoint(g).transpose() * F;
}

// The notes' screw motion: rotation by theta about the axis {q + lambda w} (|w| = 1), then
// translation by h theta along it: g = [[e^{w theta}, (I - e^{w theta}) q + h theta w], [0, 1]].
template <class T>
Pose<T> screw_motion(const Vec3<T>& w, const Vec3<T>& q, T h, T theta) {
  Pose<T> g;
  g.R = so3_exp<T>(w * theta);
  g.p = (Mat3<T>::Identity() - g.R) * q + h * theta * w;
  return g;
}

// The unit twist of that screw (erratum of DESIGN.md §6): xi = (-w x q + h w, w).
template <class T>
Vec6<T> screw_twist(const Vec3<T>& w, const Vec3<T>& q, T h) {
  Vec6<T> xi;
  xi << -w.cross(q) + h * w, w;
  return xi;
}

}  // namespace rigidbatch::reference
