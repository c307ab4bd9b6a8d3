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

// ---- SE(3) Jacobians, tangent (rho, phi) ------------------------------------------------------------

// Barfoot's Q(rho, phi) = P/2 + c (WP + PW + WPW) + c2 (WWP + PWW - 3 WPW) + c3 (WPWW + WWPW),
// P = hat(rho), W = hat(phi), with c = (t - sin t)/t^3, c2 = (t^2 + 2 cos t - 2)/(2 t^4),
// c3 = (2 t - 3 sin t + t cos t)/(2 t^5). The closed forms cancel for small t: below t = 0.1 their
// series through t^10 (first dropped terms below 1e-24).
template <class T>
Mat3<T> se3_q_block(const Vec3<T>& rho, const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  const T t = phi.norm(), t2 = t * t;
  T c = 0, c2 = 0, c3 = 0;
  if (t < T(0.1)) {
    // sum_k (-1)^k t^2k / (2k + 3)!, / (2k + 4)!, and (k + 1) / (2k + 5)!.
    T f3 = 6, f4 = 24, f5 = 120, p = 1;
    for (int k = 0; k <= 5; ++k) {
      const T sign = k % 2 ? T(-1) : T(1);
      c += sign * p / f3;
      c2 += sign * p / f4;
      c3 += sign * T(k + 1) * p / f5;
      p *= t2;
      f3 *= T((2 * k + 4) * (2 * k + 5));
      f4 *= T((2 * k + 5) * (2 * k + 6));
      f5 *= T((2 * k + 6) * (2 * k + 7));
    }
  } else {
    c = (t - sin(t)) / (t2 * t);
    c2 = (t2 + T(2) * cos(t) - T(2)) / (T(2) * t2 * t2);
    c3 = (T(2) * t - T(3) * sin(t) + t * cos(t)) / (T(2) * t2 * t2 * t);
  }
  const Mat3<T> P = hat(rho), W = hat(phi);
  return P / T(2) + c * (W * P + P * W + W * P * W) + c2 * (W * W * P + P * W * W - T(3) * W * P * W) +
         c3 * (W * P * W * W + W * W * P * W);
}

template <class T>
Mat6<T> se3_jacobian_of_blocks(const Mat3<T>& A, const Mat3<T>& U) {
  Mat6<T> J = Mat6<T>::Zero();
  J.template block<3, 3>(0, 0) = A;
  J.template block<3, 3>(3, 3) = A;
  J.template block<3, 3>(0, 3) = U;
  return J;
}

// Jl(xi) = [[Jl(phi), Q(rho, phi)], [0, Jl(phi)]]: exp(xi + d) ~ exp(Jl(xi) d) exp(xi).
template <class T>
Mat6<T> se3_left_jacobian(const Vec6<T>& xi) {
  const Vec3<T> rho = xi.template head<3>(), phi = xi.template tail<3>();
  return se3_jacobian_of_blocks<T>(so3_left_jacobian(phi), se3_q_block(rho, phi));
}

// Jr(xi) = [[Jr(phi), Q(-rho, -phi)], [0, Jr(phi)]]: exp(xi + d) ~ exp(xi) exp(Jr(xi) d).
template <class T>
Mat6<T> se3_right_jacobian(const Vec6<T>& xi) {
  const Vec3<T> rho = xi.template head<3>(), phi = xi.template tail<3>();
  return se3_jacobian_of_blocks<T>(so3_right_jacobian(phi), se3_q_block<T>(-rho, -phi));
}

// Block-triangular inverse: [[A, U], [0, A]]^{-1} = [[A^{-1}, -A^{-1} U A^{-1}], [0, A^{-1}]].
template <class T>
Mat6<T> se3_jacobian_inverse(const Mat6<T>& J) {
  const Mat3<T> Ai = J.template block<3, 3>(0, 0).inverse();
  return se3_jacobian_of_blocks<T>(Ai, -Ai * J.template block<3, 3>(0, 3) * Ai);
}
template <class T>
Mat6<T> se3_left_jacobian_inv(const Vec6<T>& xi) {
  return se3_jacobian_inverse<T>(se3_left_jacobian(xi));
}
template <class T>
Mat6<T> se3_right_jacobian_inv(const Vec6<T>& xi) {
  return se3_jacobian_inverse<T>(se3_right_jacobian(xi));
}

// ---- plus and minus, right perturbations ------------------------------------------------------------

template <class T>
Mat3<T> so3_rplus(const Mat3<T>& X, const Vec3<T>& tau) {
  return X * so3_exp(tau);
}
template <class T>
Vec3<T> so3_rminus(const Mat3<T>& Y, const Mat3<T>& X) {
  return so3_log<T>(X.transpose() * Y);
}
template <class T>
Pose<T> se3_rplus(const Pose<T>& X, const Vec6<T>& tau) {
  return se3_compose(X, se3_exp(tau));
}
template <class T>
Vec6<T> se3_rminus(const Pose<T>& Y, const Pose<T>& X) {
  return se3_log(se3_compose(se3_inverse(X), Y));
}

// Jacobians of X (+) tau: with respect to X, Ad_{exp(tau)}^{-1} (exp(tau)^T for SO(3)); with respect
// to tau, Jr(tau). Of Y (-) X = tau: Jr^{-1}(tau) with respect to Y, -Jl^{-1}(tau) with respect to X.
template <class T>
Mat3<T> so3_rplus_jacobian_x(const Vec3<T>& tau) {
  return so3_exp(tau).transpose();
}
template <class T>
Mat6<T> se3_rplus_jacobian_x(const Vec6<T>& tau) {
  return se3_adjoint(se3_inverse(se3_exp(tau)));
}

// ---- Jacobians of acting on a point, compose, inverse, exp and log ----------------------------------

// q = R p: dq/dR = -R hat(p); q = g p: dq/dg = [R, -R hat(p)] (3x6, (v, w)); dq/dp = R for both.
template <class T>
Mat3<T> so3_apply_jacobian_r(const Mat3<T>& R, const Vec3<T>& p) {
  return -R * hat(p);
}
template <class T>
Eigen::Matrix<T, 3, 6> se3_transform_jacobian_g(const Pose<T>& g, const Vec3<T>& p) {
  Eigen::Matrix<T, 3, 6> J;
  J.template block<3, 3>(0, 0) = g.R;
  J.template block<3, 3>(0, 3) = -g.R * hat(p);
  return J;
}

// d(A B)/dA = Ad_{B^{-1}} (B^T for SO(3)); d(X^{-1})/dX = -Ad_X (-R); d exp/dtau = Jr(tau);
// d log(X)/dX = Jr^{-1}(log X).
template <class T>
Mat3<T> so3_compose_jacobian_a(const Mat3<T>& B) {
  return B.transpose();
}
template <class T>
Mat6<T> se3_compose_jacobian_a(const Pose<T>& b) {
  return se3_adjoint(se3_inverse(b));
}
template <class T>
Mat3<T> so3_inverse_jacobian(const Mat3<T>& R) {
  return -R;
}
template <class T>
Mat6<T> se3_inverse_jacobian(const Pose<T>& g) {
  return -se3_adjoint(g);
}

// ---- between factors ----------------------------------------------------------------------------------

// r = log(Z^{-1} Xi^{-1} Xj); dr/dXi = -Jr^{-1}(r) Ad_{Xj^{-1} Xi}, dr/dXj = Jr^{-1}(r).
template <class T>
struct se3_between_result {
  Vec6<T> r;
  Mat6<T> J_i, J_j;
};
template <class T>
se3_between_result<T> se3_between(const Pose<T>& Z, const Pose<T>& Xi, const Pose<T>& Xj) {
  se3_between_result<T> out;
  out.r = se3_log(se3_compose(se3_inverse(Z), se3_compose(se3_inverse(Xi), Xj)));
  out.J_j = se3_right_jacobian_inv(out.r);
  out.J_i = -out.J_j * se3_adjoint(se3_compose(se3_inverse(Xj), Xi));
  return out;
}

template <class T>
struct so3_between_result {
  Vec3<T> r;
  Mat3<T> J_i, J_j;
};
template <class T>
so3_between_result<T> so3_between(const Mat3<T>& Z, const Mat3<T>& Ri, const Mat3<T>& Rj) {
  so3_between_result<T> out;
  out.r = so3_log<T>(Z.transpose() * Ri.transpose() * Rj);
  out.J_j = so3_right_jacobian_inv(out.r);
  out.J_i = -out.J_j * Rj.transpose() * Ri;
  return out;
}

}  // namespace rigidbatch::reference
