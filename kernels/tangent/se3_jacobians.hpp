#pragma once
// Register kernels: the right and left Jacobians of SE(3) and their inverses at twist coordinates
// xi = (rho, phi), 6x6 row-major (36 registers), in this library's (v, w) order:
//   Jl = [[Jl(phi), Q(rho, phi)], [0, Jl(phi)]],   Jr = [[Jr(phi), Q(-rho, -phi)], [0, Jr(phi)]],
//   J^{-1} = [[A^{-1}, -A^{-1} Q A^{-1}], [0, A^{-1}]] for either, A its SO(3) block.
#include "so3/products.hpp"
#include "tangent/q_block.hpp"
#include "tangent/so3_jacobians.hpp"

namespace rigidbatch::detail {

template <so3_jacobian_kind Kind>
constexpr bool is_right_jacobian = Kind == so3_jacobian_kind::right || Kind == so3_jacobian_kind::right_inverse;
template <so3_jacobian_kind Kind>
constexpr bool is_inverse_jacobian =
    Kind == so3_jacobian_kind::right_inverse || Kind == so3_jacobian_kind::left_inverse;

// The 6x6 from its SO(3) block A and its upper-right block U.
template <class B>
RB_KERNEL void se3_jacobian_blocks(const B* A, const B* U, B* J) {
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j) {
      J[6 * i + j] = A[3 * i + j];
      J[6 * i + j + 3] = U[3 * i + j];
      J[6 * (i + 3) + j] = B(0);
      J[6 * (i + 3) + j + 3] = A[3 * i + j];
    }
}

// The SO(3) block A (9) and upper-right block U (9) of the Jacobian Kind at xi.
template <so3_jacobian_kind Kind, class B>
RB_KERNEL void se3_jacobian_parts(const B* xi, B* A, B* U) {
  const B* rho = xi;
  const B* phi = xi + 3;
  const jacobian_coefficients<B> k = so3_jacobian_coefficients(phi);
  so3_jacobian_from<Kind>(phi, k, A);
  if constexpr (is_inverse_jacobian<Kind>) {
    B Q[9], AQ[9];
    se3_q_block<is_right_jacobian<Kind>>(rho, phi, k, Q);
    mat3_mul(A, Q, AQ);
    mat3_mul(AQ, A, U);
    RB_UNROLL for (int i = 0; i < 9; ++i) U[i] = negated(U[i]);
  } else {
    se3_q_block<is_right_jacobian<Kind>>(rho, phi, k, U);
  }
}

// A non-finite input makes all 36 outputs non-finite.
template <so3_jacobian_kind Kind, class B>
RB_KERNEL void se3_jacobian(const B* xi, B* J) {
  B A[9], U[9];
  se3_jacobian_parts<Kind>(xi, A, U);
  const B poison = nonfinite_poison(xi, 6);
  RB_UNROLL for (int i = 0; i < 9; ++i) A[i] += poison, U[i] += poison;
  se3_jacobian_blocks(A, U, J);
  RB_UNROLL for (int i = 3; i < 6; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j) J[6 * i + j] += poison;
}

}  // namespace rigidbatch::detail
