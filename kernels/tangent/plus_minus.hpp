#pragma once
// Register kernels: plus and minus on SO(3) and SE(3) in the right-perturbation convention,
// X (+) tau = X exp(tau) and Y (-) X = log(X^{-1} Y), and their Jacobians:
//   d(X (+) tau)/dX = Ad_{exp(tau)}^{-1},   d(X (+) tau)/dtau = Jr(tau),
//   d(Y (-) X)/dY = Jr^{-1}(tau),           d(Y (-) X)/dX = -Jl^{-1}(tau),  tau = Y (-) X.
// Ad of a rotation is the rotation itself.
#include "se3/adjoint.hpp"
#include "se3/compose.hpp"
#include "se3/exp.hpp"
#include "so3/log.hpp"
#include "so3/products.hpp"
#include "tangent/se3_jacobians.hpp"

namespace rigidbatch::detail {

// out = R exp(phi); with Jacobians J_R = exp(phi)^T, J_phi = Jr(phi) when J is not null (9 + 9).
template <class B>
RB_KERNEL void so3_rplus(const B* R, const B* phi, B* out, B* J) {
  const rodrigues_coefficients<B> r = rodrigues(phi[0], phi[1], phi[2]);
  B E[9];
  rodrigues_matrix(phi[0], phi[1], phi[2], r.a, r.b, E);
  mat3_mul(R, E, out);
  const B poison = nonfinite_poison(phi, 3);
  if (J) {
    mat3_transpose(E, J);
    so3_jacobian_from<so3_jacobian_kind::right>(phi, jacobian_coefficients_of(r), J + 9);
    RB_UNROLL for (int i = 0; i < 18; ++i) J[i] += poison;
  }
  RB_UNROLL for (int i = 0; i < 9; ++i) out[i] += poison;
}

// tau = log(X^T Y); with Jacobians J_Y = Jr^{-1}(tau), J_X = -Jl^{-1}(tau) when J is not null.
template <class B>
RB_KERNEL void so3_rminus(const B* Y, const B* X, B* tau, B* J) {
  B D[9];
  mat3_tmul(X, Y, D);
  so3_log(D, tau);
  if (J) {
    const jacobian_coefficients<B> k = so3_jacobian_coefficients(tau);
    so3_jacobian_from<so3_jacobian_kind::right_inverse>(tau, k, J);
    so3_jacobian_from<so3_jacobian_kind::left_inverse>(tau, k, J + 9);
    const B poison = nonfinite_poison(tau, 3);
    RB_UNROLL for (int i = 0; i < 9; ++i) J[i] += poison, J[9 + i] = negated(J[9 + i]) + poison;
  }
}

// Ad_g^{-1} = [[R^T, -R^T hat(p)], [0, R^T]] as a 6x6: row i of -R^T hat(p) is p x (column i of R).
template <class B>
RB_KERNEL void se3_adjoint_of_inverse(const B* g, B* A) {
  B Rt[9], U[9];
  mat3_transpose(g, Rt);
  RB_UNROLL for (int i = 0; i < 3; ++i) cross3(g + 9, Rt + 3 * i, U + 3 * i);
  se3_jacobian_blocks(Rt, U, A);
}

// out = g exp(xi); with Jacobians J_g = Ad_{exp(xi)}^{-1}, J_xi = Jr(xi) when J is not null
// (36 + 36).
template <class B>
RB_KERNEL void se3_rplus(const B* g, const B* xi, B* out, B* J) {
  B E[12];
  se3_exp(xi, E);
  se3_compose(g, E, out);
  if (J) {
    se3_adjoint_of_inverse(E, J);
    se3_jacobian<so3_jacobian_kind::right>(xi, J + 36);
    const B poison = nonfinite_poison(xi, 6);
    RB_UNROLL for (int i = 0; i < 36; ++i) J[i] += poison;
  }
}

// tau = log(X^{-1} Y); with Jacobians J_Y = Jr^{-1}(tau), J_X = -Jl^{-1}(tau) when J is not null.
template <class B>
RB_KERNEL void se3_rminus(const B* Y, const B* X, B* tau, B* J) {
  B D[12];
  se3_relative(X, Y, D);
  se3_log(D, tau);
  if (J) {
    se3_jacobian<so3_jacobian_kind::right_inverse>(tau, J);
    se3_jacobian<so3_jacobian_kind::left_inverse>(tau, J + 36);
    RB_UNROLL for (int i = 0; i < 36; ++i) J[36 + i] = negated(J[36 + i]);
  }
}

}  // namespace rigidbatch::detail
