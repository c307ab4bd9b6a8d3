#pragma once
// Register kernels: the action of a rotation or a pose on a point with its Jacobians, right
// perturbations. R exp(d) p ~ R p + R (d x p) = R p - R hat(p) d, so
//   d(R p)/dR = -R hat(p),   d(g p)/dg = [R, -R hat(p)] (tangent (v, w)),   d/dp = R for both.
// Row i of -R hat(p) is p x (row i of R) (hat(p)^T = -hat(p)).
#include "se3/compose.hpp"
#include "se3/cross.hpp"

namespace rigidbatch::detail {

// q = R p, J_R (9), J_p (9).
template <class B>
RB_KERNEL void so3_apply_jacobians(const B* R, const B* p, B* q, B* J) {
  mat3_apply(R, p, q);
  RB_UNROLL for (int i = 0; i < 3; ++i) cross3(p, R + 3 * i, J + 3 * i);
  RB_UNROLL for (int i = 0; i < 9; ++i) J[9 + i] = R[i];
}

// q = R p + t, J_g (3x6, 18), J_p (9).
template <class B>
RB_KERNEL void se3_transform_point_jacobians(const B* g, const B* p, B* q, B* J) {
  se3_transform_point(g, p, q);
  RB_UNROLL for (int i = 0; i < 3; ++i) {
    RB_UNROLL for (int j = 0; j < 3; ++j) J[6 * i + j] = g[3 * i + j];
    cross3(p, g + 3 * i, J + 6 * i + 3);
  }
  RB_UNROLL for (int i = 0; i < 9; ++i) J[18 + i] = g[i];
}

}  // namespace rigidbatch::detail
