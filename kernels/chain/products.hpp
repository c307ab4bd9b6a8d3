#pragma once
// Register kernels: forward kinematics and Jacobians of a product-of-exponentials chain of N
// joints. Inputs: the N joint values; uniforms: N times the joint constants of chain/joint_exp.hpp,
// then the home pose g(0) (12). The running product of the joint exponentials stays in 12
// registers from joint to joint.
#include "chain/joint_exp.hpp"
#include "se3/adjoint.hpp"
#include "se3/compose.hpp"

namespace rigidbatch::detail {

template <std::size_t N>
constexpr std::size_t chain_uniform_count = chain_joint_constants * N + 12;

// P = e^{xi_1 theta_1} ... e^{xi_m theta_m} for the first m joints (m >= 1).
template <class B>
RB_KERNEL void chain_prefix_step(const B* k, const B& theta, B* P, bool first) {
  B E[12];
  chain_joint_exp(k, theta, E);
  if (first) {
    RB_UNROLL for (int i = 0; i < 12; ++i) P[i] = E[i];
  } else {
    B Q[12];
    se3_compose(P, E, Q);
    RB_UNROLL for (int i = 0; i < 12; ++i) P[i] = Q[i];
  }
}

// g = e^{xi_1 theta_1} ... e^{xi_N theta_N} g(0).
template <std::size_t N, class B>
RB_KERNEL void chain_fk(const B* theta, const B* u, B* g) {
  B P[12];
  for (std::size_t j = 0; j < N; ++j) chain_prefix_step(u + chain_joint_constants * j, theta[j], P, j == 0);
  se3_compose(P, u + chain_joint_constants * N, g);
}

// Frame j (planes 12 j .. 12 j + 11) = e^{xi_1 theta_1} ... e^{xi_(j+1) theta_(j+1)}: the running
// product of chain_fk after each joint, so the last frame composed with g(0) is g(theta) exactly.
template <std::size_t N, class B>
RB_KERNEL void chain_frames(const B* theta, const B* u, B* P) {
  chain_prefix_step(u, theta[0], P, true);
  for (std::size_t j = 1; j < N; ++j) {
    RB_UNROLL for (int i = 0; i < 12; ++i) P[12 * j + i] = P[12 * (j - 1) + i];
    chain_prefix_step(u + chain_joint_constants * j, theta[j], P + 12 * j, false);
  }
}

// Column j (planes 6 j .. 6 j + 5): xi'_j = Ad_{P_{j-1}} xi_j = (R v_j + p x (R w_j), R w_j) with
// P_{j-1} the product of the joints before j (column 0 is xi_1 itself).
template <std::size_t N, class B>
RB_KERNEL void chain_spatial_jacobian(const B* theta, const B* u, B* J, B* P) {
  RB_UNROLL for (int i = 0; i < 3; ++i) J[i] = u[3 + i], J[3 + i] = u[i];
  for (std::size_t j = 1; j < N; ++j) {
    chain_prefix_step(u + chain_joint_constants * (j - 1), theta[j - 1], P, j == 1);
    const B* k = u + chain_joint_constants * j;
    const B xi[6] = {k[3], k[4], k[5], k[0], k[1], k[2]};
    se3_adjoint_apply(P, xi, J + 6 * j);
  }
  // P then holds the product of all joints (for the body Jacobian).
  chain_prefix_step(u + chain_joint_constants * (N - 1), theta[N - 1], P, N == 1);
}

// Column j: xi^dagger_j = Ad_{g(theta)}^{-1} xi'_j, with g(theta) including the home pose.
template <std::size_t N, class B>
RB_KERNEL void chain_body_jacobian(const B* theta, const B* u, B* J) {
  B P[12], g[12];
  chain_spatial_jacobian<N>(theta, u, J, P);
  se3_compose(P, u + chain_joint_constants * N, g);
  for (std::size_t j = 0; j < N; ++j) {
    B col[6];
    se3_adjoint_inverse_apply(g, J + 6 * j, col);
    RB_UNROLL for (int i = 0; i < 6; ++i) J[6 * j + i] = col[i];
  }
}

}  // namespace rigidbatch::detail
