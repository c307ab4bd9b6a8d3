#pragma once
// Register kernels: the rotation vector of a rotation matrix or of a quaternion.
#include "so3/rotvec_factor.hpp"
#include "so3/shepperd.hpp"

namespace rigidbatch::detail {

// phi for the quaternion Q = s (cos(t/2), omega sin(t/2)), any scale s > 0: t = 2 atan2(|v|, w)
// lies in [0, pi] and is accurate at both ends (arccos of the trace is not), and phi = v t / |v|
// does not depend on s. Where |v| = 0 the limit t/|v| -> 2/w is taken. Needs w >= 0.
template <class B>
RB_KERNEL void scaled_quat_to_rotvec(const B* Q, B* phi) {
  const B factor = rotvec_factor(sqrt(norm2(Q[1], Q[2], Q[3])), Q[0]);
  RB_UNROLL for (int k = 0; k < 3; ++k) phi[k] = Q[k + 1] * factor;
}

// The unit-quaternion case, kept under its own name for callers holding a normalised q, w >= 0.
template <class B>
RB_KERNEL void quat_to_rotvec_positive_w(const B* q, B* phi) {
  scaled_quat_to_rotvec(q, phi);
}

// Through Shepperd's scaled quaternion, with its sign made w >= 0 (theta in [0, pi]); no
// normalisation needed. A NaN or Inf entry makes the whole rotation vector NaN (the divisions
// could otherwise turn an Inf into a finite vector).
template <class B>
RB_KERNEL void so3_log(const B* R, B* phi) {
  B Q[4];
  rot3_to_scaled_quat(R, Q);
  const B sign = select(Q[0] < B(0), B(-1), B(1));
  RB_UNROLL for (int k = 0; k < 4; ++k) Q[k] *= sign;
  scaled_quat_to_rotvec(Q, phi);
  const B poison = nonfinite_poison(R, 9);
  RB_UNROLL for (int k = 0; k < 3; ++k) phi[k] += poison;
}

}  // namespace rigidbatch::detail
