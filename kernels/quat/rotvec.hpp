#pragma once
// Register kernels: quaternions from and to rotation matrices and rotation vectors.
#include "so3/log.hpp"
#include "so3/half_angle.hpp"
#include "so3/shepperd.hpp"

namespace rigidbatch::detail {

// Shepperd's divisions could turn an Inf entry into a finite quaternion: poison the element.
template <class B>
RB_KERNEL void rot3_to_quat(const B* R, B* q) {
  rot3_to_quat_shepperd(R, q);
  const B poison = nonfinite_poison(R, 9);
  RB_UNROLL for (int k = 0; k < 4; ++k) q[k] += poison;
}

// q = (cos(t/2), phi sin(t/2)/t), from the same half-angle values as so3_exp.
template <class B>
RB_KERNEL void quat_from_rotvec(const B* phi, B* q) {
  const auto k = half_angle(norm2(phi[0], phi[1], phi[2]));
  q[0] = k.c;
  q[1] = phi[0] * k.s_over_t;
  q[2] = phi[1] * k.s_over_t;
  q[3] = phi[2] * k.s_over_t;
}

// q and -q are the same rotation; taking the one with w >= 0 keeps theta in [0, pi]. Both the
// angle 2 atan2(|v|, w) and the factor theta/|v| are independent of |q|, so non-unit q is fine.
template <class B>
RB_KERNEL void quat_to_rotvec(const B* q, B* phi) {
  const B sign = select(q[0] < B(0), B(-1), B(1));
  const B h[4] = {q[0] * sign, q[1] * sign, q[2] * sign, q[3] * sign};
  quat_to_rotvec_positive_w(h, phi);
  // atan2(|v|, Inf) = 0 would make an infinite w look like the identity.
  const B poison = nonfinite_poison(q, 4);
  RB_UNROLL for (int k = 0; k < 3; ++k) phi[k] += poison;
}

}  // namespace rigidbatch::detail
