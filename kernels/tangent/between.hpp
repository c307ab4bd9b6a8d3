#pragma once
// Register kernels: the between factor of pose-graph SLAM. For a measurement Z of the relative
// motion from Xi to Xj,
//   r = log(Z^{-1} Xi^{-1} Xj),   J_i = dr/dXi = -Jr^{-1}(r) Ad_{Xj^{-1} Xi},   J_j = dr/dXj = Jr^{-1}(r)
// for right perturbations Xi exp(d), Xj exp(d): with E = Z^{-1} Xi^{-1} Xj, Z^{-1} Xi^{-1} Xj exp(d)
// = E exp(d) gives J_j, and (Xi exp(d))^{-1} Xj = exp(-d) Xi^{-1} Xj = Xi^{-1} Xj exp(-Ad_{Xj^{-1} Xi} d)
// gives J_i.
#include "tangent/plus_minus.hpp"

namespace rigidbatch::detail {

// SO(3): r (3), then J_i, J_j (9 + 9) when J is not null. Ad_{Rj^T Ri} = D^T with D = Ri^T Rj.
template <class B>
RB_KERNEL void so3_between(const B* Z, const B* Ri, const B* Rj, B* r, B* J) {
  B D[9], E[9];
  mat3_tmul(Ri, Rj, D);
  mat3_tmul(Z, D, E);
  so3_log(E, r);
  if (J) {
    B A[9];
    so3_jacobian_from<so3_jacobian_kind::right_inverse>(r, so3_jacobian_coefficients(r), A);
    const B poison = nonfinite_poison(r, 3);
    // J_i = -A D^T: entry (i, j) = -sum_m A_im D_jm.
    RB_UNROLL for (int i = 0; i < 3; ++i)
      RB_UNROLL for (int j = 0; j < 3; ++j) {
        J[3 * i + j] = negated(fma(A[3 * i], D[3 * j], fma(A[3 * i + 1], D[3 * j + 1], A[3 * i + 2] * D[3 * j + 2]))) + poison;
        J[9 + 3 * i + j] = A[3 * i + j] + poison;
      }
  }
}

// SE(3): r (6), then J_i, J_j (36 + 36) when J is not null. With D = Xi^{-1} Xj = (R, p),
// Ad_{D^{-1}} = [[R^T, N], [0, R^T]] (N = -R^T hat(p)) and Jr^{-1}(r) = [[A, U], [0, A]]:
//   J_i = -[[A R^T, A N + U R^T], [0, A R^T]].
template <class B>
RB_KERNEL void se3_between(const B* Z, const B* Xi, const B* Xj, B* r, B* J) {
  B D[12], E[12];
  se3_relative(Xi, Xj, D);
  se3_relative(Z, D, E);
  se3_log(E, r);
  if (!J) return;
  B A[9], U[9];
  se3_jacobian_parts<so3_jacobian_kind::right_inverse>(r, A, U);
  const B poison = nonfinite_poison(r, 6);
  RB_UNROLL for (int i = 0; i < 9; ++i) A[i] += poison, U[i] += poison;
  se3_jacobian_blocks(A, U, J + 36);
  B Ad[36];
  se3_adjoint_of_inverse(D, Ad);
  // J_i = -Jr^{-1} Ad_{D^{-1}}, block by block (the lower-left blocks are zero).
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j) {
      const B* Rt = Ad;  // rows 0-2, columns 0-2
      B left = A[3 * i] * Rt[j];
      B right = fma(A[3 * i], Ad[3 + j], U[3 * i] * Rt[j]);
      RB_UNROLL for (int m = 1; m < 3; ++m) {
        left = fma(A[3 * i + m], Rt[6 * m + j], left);
        right = fma(A[3 * i + m], Ad[6 * m + 3 + j], fma(U[3 * i + m], Rt[6 * m + j], right));
      }
      J[6 * i + j] = negated(left);
      J[6 * (i + 3) + j + 3] = negated(left);
      J[6 * i + j + 3] = negated(right);
      J[6 * (i + 3) + j] = B(0) + poison;
    }
}

}  // namespace rigidbatch::detail
