#pragma once
// The chain family's operations as the driver sees them: for each number of joints N (1..16),
// forward kinematics (N planes of joint values -> a pose) and the spatial and body Jacobians
// (-> 6 N planes, column j in planes 6 j .. 6 j + 5), and the joint frames (-> 12 N planes, the
// prefix products, frame j in planes 12 j .. 12 j + 11). The chain itself (joint constants and home
// pose) arrives as uniforms.
#include "chain/products.hpp"
#include "driver/op_shape.hpp"

namespace rigidbatch::detail {

template <std::size_t N>
struct chain_fk_op : op_shape<N, 12, chain_uniform_count<N>> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* u, B* out) { chain_fk<N>(in, u, out); }
};
template <std::size_t N>
struct chain_spatial_jacobian_op : op_shape<N, 6 * N, chain_uniform_count<N>> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* u, B* out) {
    B P[12];
    chain_spatial_jacobian<N>(in, u, out, P);
  }
};
template <std::size_t N>
struct chain_body_jacobian_op : op_shape<N, 6 * N, chain_uniform_count<N>> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* u, B* out) { chain_body_jacobian<N>(in, u, out); }
};

template <std::size_t N>
struct chain_frames_op : op_shape<N, 12 * N, chain_uniform_count<N>> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* u, B* out) { chain_frames<N>(in, u, out); }
};

}  // namespace rigidbatch::detail
