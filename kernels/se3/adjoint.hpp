#pragma once
// Register kernels: the adjoint of a pose, its action on twists and its transpose on wrenches.
// Ad_g = [[R, hat(p) R], [0, R]], so Ad_g xi = (R v + p x R w, R w).
#include "se3/cross.hpp"
#include "so3/products.hpp"

namespace rigidbatch::detail {

// The 6x6 matrix, row-major (36 registers).
template <class B>
RB_KERNEL void se3_adjoint(const B* g, B* A) {
  const B* p = g + 9;
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = 0; j < 3; ++j) {
      A[6 * i + j] = g[3 * i + j];
      A[6 * (i + 3) + j + 3] = g[3 * i + j];
      A[6 * (i + 3) + j] = B(0);
    }
  // Column j of hat(p) R is p x (column j of R).
  RB_UNROLL for (int j = 0; j < 3; ++j) {
    const B col[3] = {g[j], g[3 + j], g[6 + j]};
    B pc[3];
    cross3(p, col, pc);
    RB_UNROLL for (int i = 0; i < 3; ++i) A[6 * i + j + 3] = pc[i];
  }
}

// Ad_g xi = (R v + p x (R w), R w).
template <class B>
RB_KERNEL void se3_adjoint_apply(const B* g, const B* xi, B* out) {
  B Rv[3], pxw[3];
  mat3_apply(g, xi, Rv);
  mat3_apply(g, xi + 3, out + 3);
  cross3(g + 9, out + 3, pxw);
  RB_UNROLL for (int i = 0; i < 3; ++i) out[i] = Rv[i] + pxw[i];
}

// Ad_g^{-1} xi = (R^T (v - p x w), R^T w).
template <class B>
RB_KERNEL void se3_adjoint_inverse_apply(const B* g, const B* xi, B* out) {
  B pxw[3];
  cross3(g + 9, xi + 3, pxw);
  const B d[3] = {xi[0] - pxw[0], xi[1] - pxw[1], xi[2] - pxw[2]};
  mat3_tapply(g, d, out);
  mat3_tapply(g, xi + 3, out + 3);
}

// Ad_g^T F = (R^T f, R^T (tau - p x f)): the wrench transform F_c = Ad_{g_bc}^T F_b.
template <class B>
RB_KERNEL void se3_coadjoint_apply(const B* g, const B* F, B* out) {
  B pxf[3];
  cross3(g + 9, F, pxf);
  const B d[3] = {F[3] - pxf[0], F[4] - pxf[1], F[5] - pxf[2]};
  mat3_tapply(g, F, out);
  mat3_tapply(g, d, out + 3);
}

}  // namespace rigidbatch::detail
