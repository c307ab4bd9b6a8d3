#pragma once
// Scalar reference for SO(3), straight from the formulas of chapter 2 of Murray, Li & Sastry.
// Written for clarity, templated on the scalar (float, double, long double); the tests use it as
// the oracle for every batch kernel, so it shares no code with them.
#include <Eigen/Core>
#include <Eigen/LU>  // determinant
#include <cmath>

namespace rigidbatch::reference {

template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;

// hat(w) p = w x p.
template <class T>
Mat3<T> hat(const Vec3<T>& w) {
  Mat3<T> W;
  W << T(0), -w.z(), w.y(),
       w.z(), T(0), -w.x(),
       -w.y(), w.x(), T(0);
  return W;
}

// The vector of the skew-symmetric part: vee(hat(w)) = w.
template <class T>
Vec3<T> vee(const Mat3<T>& W) {
  return Vec3<T>(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / T(2);
}

// Rodrigues: exp(hat(phi)) = I + (sin t / t) hat(phi) + ((1 - cos t) / t^2) hat(phi)^2, t = |phi|.
// For small t the two coefficients come from their series, where 1 - cos t would cancel.
template <class T>
Mat3<T> so3_exp(const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T t2 = phi.squaredNorm();
  const T t = sqrt(t2);
  T a, b;
  if (t < T(1e-3)) {
    a = T(1) - t2 / T(6) + t2 * t2 / T(120);
    b = T(1) / T(2) - t2 / T(24) + t2 * t2 / T(720);
  } else {
    a = sin(t) / t;
    b = (T(1) - cos(t)) / t2;
  }
  const Mat3<T> W = hat(phi);
  return Mat3<T>::Identity() + a * W + b * W * W;
}

// log(R) with |phi| in [0, pi], by the three cases of the notes:
//  - tr R = 3 (theta = 0): phi = 0;
//  - theta near pi, including tr R = -1: the axis from the symmetric part,
//    (R + R^T)/2 - cos(theta) I = (1 - cos theta) w w^T, sign from the skew part;
//  - otherwise w = vee(R - R^T) / (2 sin theta).
// The angle is atan2(sin, cos) rather than arccos((tr R - 1)/2), which is inaccurate at both ends.
template <class T>
Vec3<T> so3_log(const Mat3<T>& R) {
  using std::atan2;
  using std::sqrt;
  const T c = (R.trace() - T(1)) / T(2);
  const Vec3<T> w = vee(R);  // = sin(theta) * axis
  const T s = w.norm();
  const T theta = atan2(s, c);
  if (s == T(0) && c > T(0)) return Vec3<T>::Zero();
  if (c > T(0)) return w * (theta / s);
  const Mat3<T> S = (R + R.transpose()) / T(2) - c * Mat3<T>::Identity();
  int i = 0;
  S.diagonal().maxCoeff(&i);
  Vec3<T> axis = S.col(i) / sqrt(S(i, i) * (T(1) - c));
  if (axis.dot(w) < T(0)) axis = -axis;
  return axis * theta;
}

template <class T>
Mat3<T> so3_compose(const Mat3<T>& A, const Mat3<T>& B) {
  return A * B;
}

template <class T>
Mat3<T> so3_inverse(const Mat3<T>& R) {
  return R.transpose();
}

template <class T>
Vec3<T> so3_apply(const Mat3<T>& R, const Vec3<T>& p) {
  return R * p;
}

// R^T R = I and det R = 1, each within tol (max abs entry of R^T R - I, and |det R - 1|).
template <class T>
bool is_rotation(const Mat3<T>& R, T tol) {
  using std::abs;
  const T orth = (R.transpose() * R - Mat3<T>::Identity()).cwiseAbs().maxCoeff();
  return orth <= tol && abs(R.determinant() - T(1)) <= tol;
}

}  // namespace rigidbatch::reference
