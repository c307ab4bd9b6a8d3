#pragma once
// Register kernels: between residuals whitened by a square-root information matrix L (Omega =
// L^T L), r_w = L r, J_w = L J, so that |r_w|^2 = r^T Omega r and J_w is its Jacobian. L is read
// as a full matrix: an upper-triangular (Cholesky) factor is one with zeros below the diagonal.
#include "tangent/between.hpp"

namespace rigidbatch::detail {

// y (N x M) = L (N x N) x (N x M), all row-major.
template <int N, int M, class B>
RB_KERNEL void mat_left_mul(const B* L, const B* x, B* y) {
  RB_UNROLL for (int i = 0; i < N; ++i)
    RB_UNROLL for (int j = 0; j < M; ++j) {
      B s = L[N * i] * x[j];
      RB_UNROLL for (int m = 1; m < N; ++m) s = fma(L[N * i + m], x[M * m + j], s);
      y[M * i + j] = s;
    }
}

// r (3), J_i, J_j (9 + 9), whitened by L (9).
template <class B>
RB_KERNEL void so3_between_whitened(const B* Z, const B* Ri, const B* Rj, const B* L, B* r, B* J) {
  B r0[3], J0[18];
  so3_between(Z, Ri, Rj, r0, J0);
  mat_left_mul<3, 1>(L, r0, r);
  mat_left_mul<3, 3>(L, J0, J);
  mat_left_mul<3, 3>(L, J0 + 9, J + 9);
}

// r (6), J_i, J_j (36 + 36), whitened by L (36).
template <class B>
RB_KERNEL void se3_between_whitened(const B* Z, const B* Xi, const B* Xj, const B* L, B* r, B* J) {
  B r0[6], J0[72];
  se3_between(Z, Xi, Xj, r0, J0);
  mat_left_mul<6, 1>(L, r0, r);
  mat_left_mul<6, 6>(L, J0, J);
  mat_left_mul<6, 6>(L, J0 + 36, J + 36);
}

}  // namespace rigidbatch::detail
