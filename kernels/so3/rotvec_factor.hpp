#pragma once
// Register kernel: theta / |v| for a quaternion (w, v) of any positive scale, with one division.
#include "simd/atan2.hpp"

namespace rigidbatch::detail {

// For n = |v| >= 0 and w >= 0: 2 atan2(n, w) / n, the factor that turns v into the rotation
// vector, and 2 / w (its limit) where n = 0. The angle is reduced as in fast_atan2, and the ratio
// there and 1/n share one division: 1/(x n).
template <class B>
RB_KERNEL B rotvec_factor(const B& n, const B& w) {
  using T = typename B::value_type;
  const auto steep = n > w;  // angle above pi/4: work with the complement
  const octant_reduction<B> o = reduce_octant(max(n, w), min(n, w));
  const auto zero = n == B(T(0));
  const B n_safe = select(zero, B(T(1)), n);
  const B inv = B(T(1)) / (o.x * n_safe);
  const B r = o.y * n_safe * inv;  // tan of the remaining angle, <= tan(pi/16)
  const B alpha = unfold_octant(small_atan_plus(r, o.offset_hi, o.offset_lo), steep);  // atan2(n, w)
  return select(zero, B(T(2)) * inv, B(T(2)) * alpha * o.x * inv);
}

}  // namespace rigidbatch::detail
