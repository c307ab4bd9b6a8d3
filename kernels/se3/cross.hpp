#pragma once
// Register kernel: the cross product of two 3-vectors (3 registers each).
#include "simd/math.hpp"

namespace rigidbatch::detail {

// q = u x w.
template <class B>
RB_KERNEL void cross3(const B* u, const B* w, B* q) {
  q[0] = fms(u[1], w[2], u[2] * w[1]);
  q[1] = fms(u[2], w[0], u[0] * w[2]);
  q[2] = fms(u[0], w[1], u[1] * w[0]);
}

}  // namespace rigidbatch::detail
