#pragma once
// Inputs and checks for the tangent-space tests: rotation vectors at the Jacobians' edges, and
// central finite differences of functions on the reference's long-double groups.
#include <cmath>
#include <vector>

#include "rigidbatch/reference/so3.hpp"
#include "support/random.hpp"

namespace rigidbatch::test {

// Rotation vectors where the Jacobians' arithmetic changes: 0, tiny angles, both sides of the
// series switches (t^2 = 1 for c, t^2 = 0.01 for d) at one ulp-scale and at larger offsets, and
// angles near pi, on oblique axes.
inline std::vector<reference::Vec3<ld>> jacobian_edge_rotation_vectors() {
  using V = reference::Vec3<ld>;
  const V axes[] = {V(1, 0, 0), V(0, 0, -1), V(1, -2, 3).normalized(), V(-0.3L, 0.5L, -0.8L).normalized()};
  std::vector<ld> angles = {0, 1e-30L, 1e-12L, 1e-8L, 1e-6L, 1e-4L, 1e-2L, 0.5L, 2, pi_ld - 1e-3L,
                            pi_ld - 1e-6L, pi_ld - 1e-9L, pi_ld};
  for (ld switch_angle : {ld(1), ld(0.1)})
    for (ld d : {ld(0), 1e-15L, 1e-12L, 1e-9L, 1e-7L, 1e-5L, 1e-3L}) {
      angles.push_back(switch_angle + d);
      angles.push_back(switch_angle - d);
    }
  std::vector<V> out;
  for (const V& a : axes)
    for (ld t : angles) out.push_back(a * t);
  return out;
}

// d/dx f at x by central differences with step h, one column per component of the tangent:
// column k = (f(k, +h) - f(k, -h)) / (2 h), where f(k, s) is the tangent of the perturbed value.
template <int N, class F>
Eigen::Matrix<ld, N, N> central_difference(F f, ld h) {
  Eigen::Matrix<ld, N, N> J;
  for (int k = 0; k < N; ++k) J.col(k) = (f(k, h) - f(k, -h)) / (2 * h);
  return J;
}

}  // namespace rigidbatch::test
