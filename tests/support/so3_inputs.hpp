#pragma once
// Inputs for SO(3) tests: random rotation vectors and rotations plus the edge cases of DESIGN.md §4.
#include <cmath>
#include <limits>
#include <vector>

#include "rigidbatch/reference/so3.hpp"
#include "rigidbatch/soa.hpp"
#include "support/batches.hpp"
#include "support/compare.hpp"
#include "support/random.hpp"

namespace rigidbatch::test {

// Rotation vectors at the edges: 0, tiny angles, pi exactly and just below, about the axes and
// oblique axes, and angles far past pi.
inline std::vector<reference::Vec3<ld>> edge_rotation_vectors() {
  using V = reference::Vec3<ld>;
  std::vector<V> axes = {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), V(-1, 0, 0), V(1, 1, 0).normalized(),
                         V(1, -2, 3).normalized(), V(-0.3L, 0.5L, -0.8L).normalized()};
  std::vector<ld> angles = {0, 1e-12L, 1e-9L, 1e-7L, 1e-6L, 1e-5L, 1e-4L, 1e-3L, 0.1L, 1,
                            pi_ld / 2, pi_ld - 1e-3L, pi_ld - 1e-5L, pi_ld - 1e-7L, pi_ld};
  std::vector<V> out;
  for (const V& a : axes)
    for (ld t : angles) out.push_back(a * t);
  return out;
}

// Rotation matrices at the edges: exp of the edge vectors, the exact axis-aligned pi rotations
// (Shepperd branches 1-3), matrices exactly on a Shepperd boundary (w = x, x = y, ...), and
// slightly non-orthonormal ones (entries perturbed by a few ulp, as rounding leaves them).
inline std::vector<reference::Mat3<ld>> edge_rotations() {
  using M = reference::Mat3<ld>;
  using V = reference::Vec3<ld>;
  std::vector<M> out;
  for (const V& phi : edge_rotation_vectors()) out.push_back(reference::so3_exp(phi));
  out.push_back(M::Identity());
  out.push_back(V(1, -1, -1).asDiagonal().toDenseMatrix());
  out.push_back(V(-1, 1, -1).asDiagonal().toDenseMatrix());
  out.push_back(V(-1, -1, 1).asDiagonal().toDenseMatrix());
  // w = x: pi/2 about x. x = y: pi about (1,1,0)/sqrt2. w = z: pi/2 about z.
  out.push_back(reference::so3_exp<ld>(V(pi_ld / 2, 0, 0)));
  out.push_back(reference::so3_exp<ld>(V(1, 1, 0).normalized() * pi_ld));
  out.push_back(reference::so3_exp<ld>(V(0, 0, pi_ld / 2)));
  out.push_back(reference::so3_exp<ld>(V(1, 1, 1).normalized() * pi_ld));
  Random r(7);
  for (int i = 0; i < 32; ++i) {
    M R = reference::so3_exp(r.rotation_vector(pi_ld));
    for (int k = 0; k < 9; ++k) R(k / 3, k % 3) *= 1 + r.uniform(-4, 4) * 1e-16L;
    out.push_back(R);
  }
  return out;
}

template <class T>
soa_batch<T, 3> to_batch(const std::vector<reference::Vec3<ld>>& v) {
  soa_batch<T, 3> b(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) b(i, k) = static_cast<T>(v[i](k));
  return b;
}
template <class T>
soa_batch<T, 9> to_batch(const std::vector<reference::Mat3<ld>>& v) {
  soa_batch<T, 9> b(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 9; ++k) b(i, k) = static_cast<T>(v[i](k / 3, k % 3));
  return b;
}

template <class T>
soa_batch<T, 3> random_rotation_vectors(std::size_t n, ld max_angle, std::uint64_t seed) {
  Random r(seed);
  std::vector<reference::Vec3<ld>> v(n);
  for (auto& x : v) x = r.rotation_vector(max_angle);
  return to_batch<T>(v);
}
template <class T>
soa_batch<T, 9> random_rotations(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  std::vector<reference::Mat3<ld>> v(n);
  for (auto& x : v) x = reference::so3_exp(r.rotation_vector(pi_ld));
  return to_batch<T>(v);
}
template <class T>
soa_batch<T, 3> random_points(std::size_t n, ld scale, std::uint64_t seed) {
  Random r(seed);
  soa_batch<T, 3> b(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) b(i, k) = static_cast<T>(r.uniform(-scale, scale));
  return b;
}

// Conversions between element values and the reference's Eigen types.
template <std::size_t K>
reference::Vec3<ld> vec3_of(const values<K>& v, std::size_t first = 0) {
  return {v[first], v[first + 1], v[first + 2]};
}
template <std::size_t K>
reference::Mat3<ld> mat3_of(const values<K>& v, std::size_t first = 0) {
  reference::Mat3<ld> M;
  for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = v[first + k];
  return M;
}
inline values<3> values_of(const reference::Vec3<ld>& v) { return {v(0), v(1), v(2)}; }
inline values<9> values_of(const reference::Mat3<ld>& M) {
  values<9> v;
  for (int k = 0; k < 9; ++k) v[k] = M(k / 3, k % 3);
  return v;
}

}  // namespace rigidbatch::test
