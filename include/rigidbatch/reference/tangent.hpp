#pragma once
// Scalar reference for the tangent-space calculus of SO(3) and SE(3) (rigidbatch/tangent.hpp):
// right-perturbation convention, X (+) tau = X exp(tau), Y (-) X = log(X^{-1} Y); SE(3) tangents
// (rho, phi). Templated on the scalar; the tests use it in long double as the oracle. The
// Jacobians are written from their closed forms (Barfoot's Q block for SE(3)); the inverses are
// matrix inverses of them, not the kernels' d formula, so a wrong coefficient cannot hide in both.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "rigidbatch/reference/se3.hpp"
#include "rigidbatch/reference/so3.hpp"

namespace rigidbatch::reference {

// b = (1 - cos t)/t^2 as 2 (sin(t/2)/t)^2 (no cancellation) and c = (t - sin t)/t^3, whose closed
// form cancels for small t: its series below t = 1e-2 (first dropped term t^8/11!, 2.5e-24).
template <class T>
void so3_jacobian_terms(T t, T& b, T& c) {
  using std::sin;
  const T t2 = t * t;
  if (t == T(0)) {
    b = T(1) / T(2);
  } else {
    const T s = sin(t / T(2)) / t;
    b = T(2) * s * s;
  }
  if (t < T(1e-2))
    c = T(1) / T(6) - t2 / T(120) + t2 * t2 / T(5040) - t2 * t2 * t2 / T(362880);
  else
    c = (t - sin(t)) / (t2 * t);
}

// Jl(phi) = I + b hat(phi) + c hat(phi)^2: exp(phi + delta) ~ exp(Jl(phi) delta) exp(phi).
template <class T>
Mat3<T> so3_left_jacobian(const Vec3<T>& phi) {
  T b, c;
  so3_jacobian_terms(phi.norm(), b, c);
  const Mat3<T> W = hat(phi);
  return Mat3<T>::Identity() + b * W + c * W * W;
}

// Jr(phi) = I - b hat(phi) + c hat(phi)^2: exp(phi + delta) ~ exp(phi) exp(Jr(phi) delta).
template <class T>
Mat3<T> so3_right_jacobian(const Vec3<T>& phi) {
  T b, c;
  so3_jacobian_terms(phi.norm(), b, c);
  const Mat3<T> W = hat(phi);
  return Mat3<T>::Identity() - b * W + c * W * W;
}

template <class T>
Mat3<T> so3_left_jacobian_inv(const Vec3<T>& phi) {
  return so3_left_jacobian(phi).inverse();
}
template <class T>
Mat3<T> so3_right_jacobian_inv(const Vec3<T>& phi) {
  return so3_right_jacobian(phi).inverse();
}

}  // namespace rigidbatch::reference
