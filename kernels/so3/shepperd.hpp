#pragma once
// Register kernel: the unit quaternion of a rotation matrix, by Shepperd's method, lane by lane.
#include "simd/math.hpp"

namespace rigidbatch::detail {

// q = (w, x, y, z) with w >= 0. Of 4w^2, 4x^2, 4y^2, 4z^2 (= 1 + tr R, 1 + r00 - r11 - r22, ...)
// the largest is taken from a square root, the other three components from sums and differences
// of off-diagonal entries divided by it: no component is ever a small square root, so every
// component keeps full absolute accuracy, including near theta = pi. Ties pick the earliest.
template <class B>
RB_KERNEL void rot3_to_quat_shepperd(const B* R, B* q) {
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

  // Each component is numerator / (2 sqrt(t)); the largest has numerator t. The sign of the scale
  // makes w >= 0.
  const B w = select(is3, d2, select(is2, d1, select(is1, d0, t)));
  const B x = select(is3, s02, select(is2, s01, select(is1, t, d0)));
  const B y = select(is3, s12, select(is2, t, select(is1, s01, d1)));
  const B z = select(is3, t, select(is2, s12, select(is1, s02, d2)));
  const B scale = select(w < B(0), B(-0.5), B(0.5)) / sqrt(t);
  q[0] = w * scale;
  q[1] = x * scale;
  q[2] = y * scale;
  q[3] = z * scale;
}

}  // namespace rigidbatch::detail
