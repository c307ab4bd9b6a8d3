#pragma once
// Random benchmark inputs (not a short repeating pattern, so branchy peers are not flattered by a
// branch predictor that has learned it).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>

#include "rigidbatch/reference/so3.hpp"
#include "rigidbatch/soa.hpp"
#include "support/batches.hpp"  // tests/support: shared with the tests

namespace rigidbatch::bench {

using test::join;

// The Eigen types the peer loops use.
template <class T> using V3 = Eigen::Matrix<T, 3, 1>;
template <class T> using V4 = Eigen::Matrix<T, 4, 1>;
template <class T> using M3 = Eigen::Matrix<T, 3, 3>;
template <class T> using Q = Eigen::Quaternion<T>;

template <class T>
soa_batch<T, 3> random_rotation_vectors(std::size_t n, std::uint64_t seed, double max_angle = M_PI) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0, max_angle);
  soa_batch<T, 3> b(n);
  for (std::size_t i = 0; i < n; ++i) {
    double v[3] = {normal(g), normal(g), normal(g)};
    const double s = angle(g) / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; ++k) b(i, k) = static_cast<T>(v[k] * s);
  }
  return b;
}

template <class T>
soa_batch<T, 9> random_rotations(std::size_t n, std::uint64_t seed) {
  const auto phi = random_rotation_vectors<double>(n, seed);
  soa_batch<T, 9> R(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto M = reference::so3_exp<double>({phi(i, 0), phi(i, 1), phi(i, 2)});
    for (int k = 0; k < 9; ++k) R(i, k) = static_cast<T>(M(k / 3, k % 3));
  }
  return R;
}

// Euler angles: outer in [-3.1, 3.1], middle 0.02 away from gimbal lock (Tait-Bryan sequences
// [-1.55, 1.55], proper ones (a1 = a3) [0.02, 3.12]): no angle within rounding of +-pi or of lock,
// where equally right answers differ and the result check would flag them.
template <class T>
soa_batch<T, 3> random_euler_angles(std::size_t n, std::uint64_t seed, bool proper = false) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> outer(-3.1, 3.1), middle(proper ? 0.02 : -1.55, proper ? 3.12 : 1.55);
  soa_batch<T, 3> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    e(i, 0) = static_cast<T>(outer(g));
    e(i, 1) = static_cast<T>(middle(g));
    e(i, 2) = static_cast<T>(outer(g));
  }
  return e;
}

template <class T>
soa_batch<T, 3> random_points(std::size_t n, std::uint64_t seed, double scale = 10) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  soa_batch<T, 3> b(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) b(i, k) = static_cast<T>(u(g));
  return b;
}

// Interpolation parameters t in [0, 1], one per element, as when resampling a pose stream (the
// first coordinate of random points in [-0.5, 0.5], shifted).
template <class T>
soa_batch<T, 1> random_fractions(std::size_t n, std::uint64_t seed) {
  soa_batch<T, 1> t(n);
  const auto u = random_points<T>(n, seed, 0.5);
  for (std::size_t i = 0; i < n; ++i) t(i, 0) = u(i, 0) + T(0.5);
  return t;
}

template <class T, std::size_t K>
Eigen::Matrix<T, 3, 1> vec3_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  return {b(i, first), b(i, first + 1), b(i, first + 2)};
}
template <class T, std::size_t K>
Eigen::Matrix<T, 3, 3> mat3_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  Eigen::Matrix<T, 3, 3> M;
  for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = b(i, first + k);
  return M;
}
template <class T, std::size_t K>
Eigen::Matrix<T, 4, 1> vec4_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  return {b(i, first), b(i, first + 1), b(i, first + 2), b(i, first + 3)};
}
template <class T, std::size_t K>
void put_vec4(soa_batch<T, K>& b, std::size_t i, const Eigen::Matrix<T, 4, 1>& v) {
  for (int k = 0; k < 4; ++k) b(i, k) = v(k);
}
template <class T, std::size_t K>
void put_vec3(soa_batch<T, K>& b, std::size_t i, const Eigen::Matrix<T, 3, 1>& v) {
  for (int k = 0; k < 3; ++k) b(i, k) = v(k);
}
template <class T, std::size_t K>
void put_mat3(soa_batch<T, K>& b, std::size_t i, const Eigen::Matrix<T, 3, 3>& M) {
  for (int k = 0; k < 9; ++k) b(i, k) = M(k / 3, k % 3);
}

}  // namespace rigidbatch::bench
