#pragma once
// The grasp family's operations as the driver sees them: for K = 1..8 contacts, K contact poses
// (12 K planes, per element or uniform) and K contact wrenches (6 K planes) -> the net wrench (6).
#include "driver/op_shape.hpp"
#include "grasp/net_wrench.hpp"

namespace rigidbatch::detail {

// Inputs: the contact poses, then the contact wrenches.
template <std::size_t K>
struct grasp_wrench_op : op_shape<18 * K, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    grasp_net_wrench<K>(in, in + 12 * K, out);
  }
};
// The contact poses are uniforms (broadcast registers), the wrenches the inputs: the same
// arithmetic as grasp_wrench_op, so the same bits for the same poses.
template <std::size_t K>
struct grasp_wrench_fixed_op : op_shape<6 * K, 6, 12 * K> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* u, B* out) { grasp_net_wrench<K>(u, in, out); }
};

}  // namespace rigidbatch::detail
