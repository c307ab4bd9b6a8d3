#pragma once
// Register kernel: the SE(3) geodesic between two poses.
#include "se3/compose.hpp"
#include "se3/exp.hpp"

namespace rigidbatch::detail {

// c = a exp(t log(a^{-1} b)). log returns theta in [0, pi], so the path is the shorter screw
// motion; at theta = pi exactly either of the two is taken.
template <class B>
RB_KERNEL void se3_interpolate(const B* a, const B* b, const B& t, B* c) {
  B rel[12], xi[6], step[12];
  se3_relative(a, b, rel);
  se3_log(rel, xi);
  RB_UNROLL for (int k = 0; k < 6; ++k) xi[k] *= t;
  se3_exp(xi, step);
  se3_compose(a, step, c);
}

}  // namespace rigidbatch::detail
