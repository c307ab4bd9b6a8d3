#pragma once
// Register kernel: the SE(3) geodesic between two translation + quaternion poses, the same
// screw motion as se3_interpolate computed without 3x3 matrices.
#include "quat/rotvec.hpp"
#include "se3/exp.hpp"
#include "tq/algebra.hpp"

namespace rigidbatch::detail {

// c = a exp(t log(a^{-1} b)). The log's rotation part is the rotation vector of the relative
// quaternion's w >= 0 representative (theta in [0, pi], as so3_log gives se3_interpolate), its
// translation part rho = J^{-1} p; the step's quaternion and J come from one set of half-angle
// values (rodrigues), as in quat_from_rotvec and se3_exp. A non-finite input (a, b or t) makes all
// 7 outputs non-finite, as the 12 of se3_interpolate.
template <class B>
RB_KERNEL void tq_interpolate(const B* a, const B* b, const B& t, B* c) {
  B rel[7], phi[3], rho[3], step[7];
  tq_relative(a, b, rel);
  quat_to_rotvec(rel + 3, phi);
  const auto k = rodrigues(phi[0], phi[1], phi[2]);
  se3_jacobian_apply(phi, B(-0.5), se3_inverse_jacobian_d(k), rel, rho);
  RB_UNROLL for (int i = 0; i < 3; ++i) phi[i] *= t, rho[i] *= t;
  const auto kt = rodrigues(phi[0], phi[1], phi[2]);
  se3_jacobian_apply(phi, kt.b, se3_jacobian_c(kt), rho, step);
  step[3] = kt.c;
  RB_UNROLL for (int i = 0; i < 3; ++i) step[4 + i] = phi[i] * kt.s_over_t;
  tq_compose(a, step, c);
  B all[15];
  RB_UNROLL for (int i = 0; i < 7; ++i) all[i] = a[i], all[7 + i] = b[i];
  all[14] = t;
  const B poison = nonfinite_poison(all, 15);
  RB_UNROLL for (int i = 0; i < 7; ++i) c[i] += poison;
}

}  // namespace rigidbatch::detail
