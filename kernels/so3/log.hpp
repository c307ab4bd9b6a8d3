#pragma once
// Register kernel: the rotation vector of a rotation matrix.
#include "so3/shepperd.hpp"

namespace rigidbatch::detail {

// Through the unit quaternion q = (cos(t/2), omega sin(t/2)) with w >= 0, so t = 2 atan2(|v|, w)
// lies in [0, pi] and is accurate at both ends (arccos of the trace is not). phi = v * t/|v|;
// where |v| = 0 the limit t/|v| -> 2/w is selected.
template <class B>
RB_KERNEL void quat_to_rotvec_positive_w(const B* q, B* phi) {
  const B n = sqrt(norm2(q[1], q[2], q[3]));
  const B theta = B(2) * atan2(n, q[0]);
  const auto zero = n == B(0);
  const B factor = select(zero, B(2) / q[0], theta / select(zero, B(1), n));
  phi[0] = q[1] * factor;
  phi[1] = q[2] * factor;
  phi[2] = q[3] * factor;
}

// A NaN or Inf entry makes the whole rotation vector NaN (Shepperd's divisions could otherwise
// turn an Inf into a finite vector).
template <class B>
RB_KERNEL void so3_log(const B* R, B* phi) {
  B q[4];
  rot3_to_quat_shepperd(R, q);
  quat_to_rotvec_positive_w(q, phi);
  const B poison = nonfinite_poison(R, 9);
  RB_UNROLL for (int k = 0; k < 3; ++k) phi[k] += poison;
}

}  // namespace rigidbatch::detail
