#pragma once
// Scalar reference for product-of-exponentials chains (Murray, Li & Sastry, chapter 3): forward
// kinematics g(theta) = e^{xi_1 theta_1} ... e^{xi_n theta_n} g(0) and the spatial and body
// Jacobians, from the general se3_exp of each joint's twist times its angle (no joint-type
// shortcuts: those are the batch kernels' business). Templated on the scalar; the oracle of the
// chain tests.
#include <vector>

#include "rigidbatch/reference/se3.hpp"

namespace rigidbatch::reference {

template <class T>
struct Chain {
  std::vector<Vec6<T>> twists;  // xi_i = (v_i, w_i) in the base frame at theta = 0
  Pose<T> home;                 // g(0)
};

// The product e^{xi_1 theta_1} ... e^{xi_k theta_k} of the first k joints (k = 0: identity).
template <class T>
Pose<T> chain_prefix(const Chain<T>& c, const std::vector<T>& theta, std::size_t k) {
  Pose<T> g;
  for (std::size_t i = 0; i < k; ++i) g = se3_compose(g, se3_exp<T>(c.twists[i] * theta[i]));
  return g;
}

template <class T>
Pose<T> chain_forward_kinematics(const Chain<T>& c, const std::vector<T>& theta) {
  return se3_compose(chain_prefix(c, theta, c.twists.size()), c.home);
}

// Joint frames: the prefix products of the first 1, 2, ..., n joints.
template <class T>
std::vector<Pose<T>> chain_joint_frames(const Chain<T>& c, const std::vector<T>& theta) {
  std::vector<Pose<T>> P;
  for (std::size_t i = 1; i <= c.twists.size(); ++i) P.push_back(chain_prefix(c, theta, i));
  return P;
}

// Column i: xi'_i = Ad_{e^{xi_1 theta_1} ... e^{xi_(i-1) theta_(i-1)}} xi_i (6 x n).
template <class T>
Eigen::Matrix<T, 6, Eigen::Dynamic> chain_spatial_jacobian(const Chain<T>& c, const std::vector<T>& theta) {
  Eigen::Matrix<T, 6, Eigen::Dynamic> J(6, c.twists.size());
  for (std::size_t i = 0; i < c.twists.size(); ++i)
    J.col(i) = se3_adjoint(chain_prefix(c, theta, i)) * c.twists[i];
  return J;
}

// Column i: xi^dagger_i = Ad^{-1}_{e^{xi_i theta_i} ... e^{xi_n theta_n} g(0)} xi_i.
template <class T>
Eigen::Matrix<T, 6, Eigen::Dynamic> chain_body_jacobian(const Chain<T>& c, const std::vector<T>& theta) {
  const std::size_t n = c.twists.size();
  Eigen::Matrix<T, 6, Eigen::Dynamic> J(6, n);
  for (std::size_t i = 0; i < n; ++i) {
    Pose<T> tail = c.home;
    for (std::size_t j = n; j-- > i;) tail = se3_compose(se3_exp<T>(c.twists[j] * theta[j]), tail);
    J.col(i) = se3_adjoint(se3_inverse(tail)) * c.twists[i];  // Ad_g^{-1} = Ad_{g^{-1}}
  }
  return J;
}

}  // namespace rigidbatch::reference
