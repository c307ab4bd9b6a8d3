#pragma once
// Register kernel: the unit quaternion of a rotation matrix, by Shepperd's method, lane by lane.
#include "simd/math.hpp"

namespace rigidbatch::detail {

// Shepperd's method: of 4w^2, 4x^2, 4y^2, 4z^2 (= 1 + tr R, 1 + r00 - r11 - r22, ...) the largest,
// t, stands for its own component, the other three are sums and differences of off-diagonal
// entries. The result is the quaternion of R times 2 sqrt(t), of either sign: no component is a
// small square root, so every one keeps full accuracy relative to the whole, near theta = pi too.
// Ties pick the earliest. Callers that only need ratios of components (the rotation vector) stop
// here and save the square root and division of normalising. Returns t.
template <class B>
RB_KERNEL B rot3_to_scaled_quat(const B* R, B* Q) {
  const B &r00 = R[0], &r01 = R[1], &r02 = R[2];
  const B &r10 = R[3], &r11 = R[4], &r12 = R[5];
  const B &r20 = R[6], &r21 = R[7], &r22 = R[8];
  const B one(1);
  const B t0 = one + r00 + r11 + r22;
  const B t1 = one + r00 - r11 - r22;
  const B t2 = one - r00 + r11 - r22;
  const B t3 = one - r00 - r11 + r22;
  // Antisymmetric and symmetric off-diagonal combinations (each is 4 * a product of components).
  const B d0 = r21 - r12, d1 = r02 - r20, d2 = r10 - r01;
  const B s01 = r01 + r10, s02 = r02 + r20, s12 = r12 + r21;

  const auto pick1 = (t1 > t0);
  const B t01 = select(pick1, t1, t0);
  const auto pick2 = (t2 > t01);
  const B t012 = select(pick2, t2, t01);
  const auto pick3 = (t3 > t012);
  const B t = select(pick3, t3, t012);
  // Lane masks for "component k is the largest".
  const auto is3 = pick3;
  const auto is2 = pick2 && !pick3;
  const auto is1 = pick1 && !pick2 && !pick3;

  Q[0] = select(is3, d2, select(is2, d1, select(is1, d0, t)));
  Q[1] = select(is3, s02, select(is2, s01, select(is1, t, d0)));
  Q[2] = select(is3, s12, select(is2, t, select(is1, s01, d1)));
  Q[3] = select(is3, t, select(is2, s12, select(is1, s02, d2)));
  return t;
}

// q = (w, x, y, z), the unit quaternion of R with w >= 0.
template <class B>
RB_KERNEL void rot3_to_quat_shepperd(const B* R, B* q) {
  B Q[4];
  const B t = rot3_to_scaled_quat(R, Q);
  const B scale = select(Q[0] < B(0), B(-0.5), B(0.5)) / sqrt(t);
  RB_UNROLL for (int k = 0; k < 4; ++k) q[k] = Q[k] * scale;
}

}  // namespace rigidbatch::detail
