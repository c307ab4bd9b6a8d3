#pragma once
// Register kernels: products with rotation matrices (row-major, 9 registers).
#include "simd/math.hpp"

namespace rigidbatch::detail {

// C = A B.
template <class B>
RB_KERNEL void mat3_mul(const B* A, const B* Bm, B* C) {
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j)
      C[3 * i + j] = fma(A[3 * i], Bm[j], fma(A[3 * i + 1], Bm[3 + j], A[3 * i + 2] * Bm[6 + j]));
}

// C = A^T B.
template <class B>
RB_KERNEL void mat3_tmul(const B* A, const B* Bm, B* C) {
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j)
      C[3 * i + j] = fma(A[i], Bm[j], fma(A[3 + i], Bm[3 + j], A[6 + i] * Bm[6 + j]));
}

// At = A^T.
template <class B>
RB_KERNEL void mat3_transpose(const B* A, B* At) {
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j) At[3 * i + j] = A[3 * j + i];
}

// q = A p.
template <class B>
RB_KERNEL void mat3_apply(const B* A, const B* p, B* q) {
  RB_UNROLL for (int i = 0; i < 3; ++i) q[i] = fma(A[3 * i], p[0], fma(A[3 * i + 1], p[1], A[3 * i + 2] * p[2]));
}

// q = A^T p.
template <class B>
RB_KERNEL void mat3_tapply(const B* A, const B* p, B* q) {
  RB_UNROLL for (int i = 0; i < 3; ++i) q[i] = fma(A[i], p[0], fma(A[3 + i], p[1], A[6 + i] * p[2]));
}

}  // namespace rigidbatch::detail
