#pragma once
// Register kernels: compose, inverse, exp and log with their Jacobians in the same pass, right
// perturbations (tangent/plus_minus.hpp's conventions):
//   d(A B)/dA = Ad_{B^{-1}} (B^T for SO(3)), d(A B)/dB = I (not written);
//   d(X^{-1})/dX = -Ad_X (-R);   d exp(tau)/dtau = Jr(tau);   d log(X)/dX = Jr^{-1}(log X).
// (A exp(d)) B = A B exp(Ad_{B^{-1}} d); (X exp(d))^{-1} = X^{-1} exp(-Ad_X d).
#include "se3/adjoint.hpp"
#include "tangent/plus_minus.hpp"

namespace rigidbatch::detail {

// C = A B, J_A = B^T.
template <class B>
RB_KERNEL void so3_compose_jacobian(const B* A, const B* Bm, B* C, B* J) {
  mat3_mul(A, Bm, C);
  mat3_transpose(Bm, J);
}

// c = a b, J_a = Ad_{b^{-1}}.
template <class B>
RB_KERNEL void se3_compose_jacobian(const B* a, const B* b, B* c, B* J) {
  se3_compose(a, b, c);
  se3_adjoint_of_inverse(b, J);
}

// R^T, J = -R.
template <class B>
RB_KERNEL void so3_inverse_jacobian(const B* R, B* Rinv, B* J) {
  mat3_transpose(R, Rinv);
  RB_UNROLL for (int i = 0; i < 9; ++i) J[i] = negated(R[i]);
}

// g^{-1}, J = -Ad_g.
template <class B>
RB_KERNEL void se3_inverse_jacobian(const B* g, B* ginv, B* J) {
  se3_inverse(g, ginv);
  se3_adjoint(g, J);
  RB_UNROLL for (int i = 0; i < 36; ++i) J[i] = negated(J[i]);
}

// exp(phi) and Jr(phi) from one set of Rodrigues coefficients.
template <class B>
RB_KERNEL void so3_exp_jacobian(const B* phi, B* R, B* J) {
  const rodrigues_coefficients<B> k = rodrigues(phi[0], phi[1], phi[2]);
  rodrigues_matrix(phi[0], phi[1], phi[2], k.a, k.b, R);
  so3_jacobian_from<so3_jacobian_kind::right>(phi, jacobian_coefficients_of(k), J);
  const B poison = nonfinite_poison(phi, 3);
  RB_UNROLL for (int i = 0; i < 9; ++i) J[i] += poison, R[i] += poison;
}

template <class B>
RB_KERNEL void se3_exp_jacobian(const B* xi, B* g, B* J) {
  se3_exp(xi, g);
  se3_jacobian<so3_jacobian_kind::right>(xi, J);
}

// log(R) and Jr^{-1} at it (so3_log makes phi non-finite for a non-finite R, and with it J).
template <class B>
RB_KERNEL void so3_log_jacobian(const B* R, B* phi, B* J) {
  so3_log(R, phi);
  so3_jacobian<so3_jacobian_kind::right_inverse>(phi, J);
}

template <class B>
RB_KERNEL void se3_log_jacobian(const B* g, B* xi, B* J) {
  se3_log(g, xi);
  se3_jacobian<so3_jacobian_kind::right_inverse>(xi, J);
}

}  // namespace rigidbatch::detail
