#pragma once
// Batched forward kinematics and Jacobians of product-of-exponentials chains (Murray, Li &
// Sastry, chapter 3): a chain of n joints (1 <= n <= 16), each a revolute, prismatic or general
// screw joint given by its twist xi_i = (v_i, w_i) in the base frame at the home configuration,
// and the home pose g(0) of the tool frame. For N joint vectors theta (n planes, joint i in plane
// i; soa_batch<T, n> or joints_<n>_batch<T>):
//   g(theta) = e^{xi_1 theta_1} ... e^{xi_n theta_n} g(0)                       forward kinematics
//   J^s column i = Ad_{e^{xi_1 theta_1} ... e^{xi_(i-1) theta_(i-1)}} xi_i         spatial Jacobian
//   J^b column i = Ad_{g(theta)}^{-1} (J^s column i)                             body Jacobian
// so that V^s = J^s dtheta and V^b = J^b dtheta are the tool's spatial and body velocities.
// Jacobians are 6 n planes (jacobian_<n>_batch<T>): column i, a twist (v, w), in planes 6 i .. 6 i + 5.
//
// Joint frames (for collision checking and drawing): chain_joint_frames writes, for i = 1..n,
//   P_i(theta) = e^{xi_1 theta_1} ... e^{xi_i theta_i}                           12 n planes
// (frames_<n>_batch<T>, P_i in planes 12 (i - 1) .. 12 (i - 1) + 11, the pose layout). The chain
// holds no link frames of its own (only the joint twists and the tool's home pose), so "joint
// frame i" is this motion of link i, the body that joint i moves, from its home placement: a point
// x of link i, given in base coordinates at theta = 0, is at P_i x; a link frame M_i given at home
// is at P_i M_i (se3_compose). P_n g(0) = g(theta), and P_i is the forward kinematics of the first
// i joints with home pose I. The products are chain_forward_kinematics' own running product, so
// P_n composed with g(0) (se3_compose) equals chain_forward_kinematics bit for bit. Errors (as
// for forward kinematics below), float / double: up to 1.0e-6 / 2.2e-15 over the frames of chains
// of up to 16 joints; the tests bound frame i by i times 1e-6 / 2e-15.
//
// Each joint's exponential uses the unit-axis forms (no general se3_exp, no division): revolute
// R = I + sin(t) hat(w) + (1 - cos(t)) hat(w)^2, p = (I - R)(w x v); prismatic (I, t v); screw the
// revolute form plus t (w.v) w. The running product stays in registers along the chain.
//
// Argument checks as in rigidbatch/se3.hpp, plus: the chain must have exactly n joints (the
// planes of theta). NaN or Inf in a joint value gives non-finite outputs in that element only.
// Errors (max measured by the tests over random joint values in [-pi, pi] and the rows 0, pi and
// -pi, chains of 1..16 mixed joints with axes up to 1 from the origin; rotation entries and angular
// parts absolute, translations and linear parts relative to the reach max(1, |p(0)| + sum |v_i|)),
// float / double: forward kinematics of 6 joints 1.3e-6 / 2.1e-15; spatial Jacobian up to
// 8.6e-7 / 1.5e-15 and body Jacobian up to 1.7e-6 / 2.8e-15 for up to 16 joints. The tests bound
// them by n times 1e-6 / 2e-15 for n joints. Joint values beyond +-pi are fine (range reduction),
// slower past 64 pi in float.
#include <array>
#include <cstddef>
#include <vector>

#include "rigidbatch/soa.hpp"

// The library's symbols are hidden but for what the public headers declare.
#pragma GCC visibility push(default)
namespace rigidbatch {

enum class joint_type { revolute, prismatic, screw };

// A joint: its type and its twist xi = (v, w) in the base frame at theta = 0.
struct joint {
  joint_type type = joint_type::revolute;
  std::array<double, 6> twist{};
};

// A revolute joint about the unit axis w through the point q: xi = (-w x q, w).
joint revolute_joint(const std::array<double, 3>& w, const std::array<double, 3>& q);
// A prismatic joint along the unit direction v: xi = (v, 0).
joint prismatic_joint(const std::array<double, 3>& v);
// A screw joint about the unit axis w through q with pitch h: xi = (-w x q + h w, w).
joint screw_joint(const std::array<double, 3>& w, const std::array<double, 3>& q, double pitch);

constexpr std::size_t max_chain_joints = 16;

class chain {
 public:
  // Checks its input and throws rigidbatch::error naming the joint and what is wrong: 1..16
  // joints; every value finite; revolute: |w| = 1 and w.v = 0 (within 1e-6, relative to
  // max(1, |v|) for w.v); prismatic: w = 0 exactly and |v| = 1 (within 1e-6); screw: |w| = 1
  // (within 1e-6); home: finite, its R orthonormal with det R = 1 (within 1e-6). A revolute
  // joint's w.v within the tolerance is taken as 0 (its pitch is 0 by definition).
  // home: R row-major, then p (the pose layout of rigidbatch/se3.hpp).
  chain(std::vector<joint> joints, const std::array<double, 12>& home);

  std::size_t size() const { return joints_.size(); }
  const std::vector<joint>& joints() const { return joints_; }
  const std::array<double, 12>& home() const { return home_; }

  // The constants the kernels receive (15 per joint, then the home pose), in each type.
  const std::vector<float>& kernel_constants(float) const { return f32_; }
  const std::vector<double>& kernel_constants(double) const { return f64_; }

 private:
  std::vector<joint> joints_;
  std::array<double, 12> home_;
  std::vector<float> f32_;
  std::vector<double> f64_;
};

#define RIGIDBATCH_CHAIN_FUNCTIONS(n, T)                                                                  \
  void chain_forward_kinematics(const chain& c, soa_view<const T, n> theta, pose_view<T> g);             \
  void chain_spatial_jacobian(const chain& c, soa_view<const T, n> theta, soa_view<T, 6 * (n)> J);       \
  void chain_body_jacobian(const chain& c, soa_view<const T, n> theta, soa_view<T, 6 * (n)> J);        \
  void chain_joint_frames(const chain& c, soa_view<const T, n> theta, soa_view<T, 12 * (n)> P);
#define RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(n) RIGIDBATCH_CHAIN_FUNCTIONS(n, float) RIGIDBATCH_CHAIN_FUNCTIONS(n, double)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(1)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(2)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(3)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(4)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(5)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(6)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(7)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(8)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(9)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(10)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(11)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(12)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(13)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(14)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(15)
RIGIDBATCH_CHAIN_FUNCTIONS_BOTH(16)
#undef RIGIDBATCH_CHAIN_FUNCTIONS_BOTH
#undef RIGIDBATCH_CHAIN_FUNCTIONS

}  // namespace rigidbatch
#pragma GCC visibility pop
