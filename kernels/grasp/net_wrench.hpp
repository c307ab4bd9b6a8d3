#pragma once
// Register kernel: the net wrench on an object from K contact wrenches,
//   F_o = sum_i Ad_{g_i^-1}^T F_i,  Ad_{g^-1}^T = [[R, 0], [hat(p) R, R]],
// so contact i adds f = R f_i to the force and p x f + R tau_i to the torque (g_i = (R, p) the
// contact frame in the object frame). Contacts are summed in order 0 .. K-1, the first one
// without an addition, so one contact at the identity returns its own wrench bit for bit.
#include <cstddef>

#include "se3/cross.hpp"
#include "so3/products.hpp"

namespace rigidbatch::detail {

// Contact i's pose is at g + pose_step * i: 12 consecutive registers of a per-element pose
// (pose_step 12), the same for uniforms.
template <std::size_t K, class B>
RB_KERNEL void grasp_net_wrench(const B* g, const B* F, B* out) {
  RB_UNROLL for (std::size_t i = 0; i < K; ++i) {
    const B* gi = g + 12 * i;
    const B* Fi = F + 6 * i;
    B f[3], Rt[3], pxf[3];
    mat3_apply(gi, Fi, f);
    mat3_apply(gi, Fi + 3, Rt);
    cross3(gi + 9, f, pxf);
    if (i == 0) {
      RB_UNROLL for (int c = 0; c < 3; ++c) out[c] = f[c], out[3 + c] = pxf[c] + Rt[c];
    } else {
      RB_UNROLL for (int c = 0; c < 3; ++c) out[c] += f[c], out[3 + c] += pxf[c] + Rt[c];
    }
  }
}

}  // namespace rigidbatch::detail
