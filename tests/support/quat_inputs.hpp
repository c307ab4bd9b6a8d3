#pragma once
// Inputs for quaternion and Euler-angle tests: random unit quaternions and the edge cases of
// issue 3 (q and -q, 0 and pi about axes and oblique axes, non-unit scales 1e-3 ... 1e3).
#include <cmath>
#include <vector>

#include "rigidbatch/reference/euler.hpp"
#include "rigidbatch/reference/quat.hpp"
#include "support/so3_inputs.hpp"

namespace rigidbatch::test {

using Q4 = reference::Vec4<ld>;

inline Q4 quat_of_rotvec(const reference::Vec3<ld>& phi) { return reference::quat_from_rotvec(phi); }

// Unit quaternions from the edge rotation vectors, each also negated (q and -q).
inline std::vector<Q4> edge_quaternions() {
  std::vector<Q4> out;
  for (const auto& phi : edge_rotation_vectors()) {
    out.push_back(quat_of_rotvec(phi));
    out.push_back(-quat_of_rotvec(phi));
  }
  // Exact axis-aligned pi rotations (w = 0) and the identity.
  out.push_back(Q4(1, 0, 0, 0));
  out.push_back(Q4(0, 1, 0, 0));
  out.push_back(Q4(0, 0, 1, 0));
  out.push_back(Q4(0, 0, 0, 1));
  out.push_back(Q4(0, 0, 0, -1));
  out.push_back(Q4(0.5L, 0.5L, 0.5L, 0.5L));
  return out;
}

// Random unit quaternions scaled by factors log-uniform in [1e-3, 1e3].
inline std::vector<Q4> scaled_quaternions(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  std::vector<Q4> out(n);
  for (auto& q : out) q = quat_of_rotvec(r.rotation_vector(pi_ld)) * r.log_uniform(1e-3L, 1e3L);
  return out;
}

inline std::vector<Q4> random_unit_quaternions(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  std::vector<Q4> out(n);
  // Uniform on the sphere, both signs of w.
  for (auto& q : out) {
    q = quat_of_rotvec(r.rotation_vector(pi_ld));
    if (r.index(2)) q = -q;
  }
  return out;
}

template <class T>
soa_batch<T, 4> to_batch(const std::vector<Q4>& v) {
  soa_batch<T, 4> b(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 4; ++k) b(i, k) = static_cast<T>(v[i](k));
  return b;
}

template <std::size_t K>
Q4 quat_of(const values<K>& v, std::size_t first = 0) {
  return {v[first], v[first + 1], v[first + 2], v[first + 3]};
}
inline values<4> values_of(const Q4& q) { return {q(0), q(1), q(2), q(3)}; }



// Angle difference folded into [-pi, pi]: outer Euler angles at +-pi may come out either way.
inline ld angle_difference(ld a, ld b) {
  ld d = std::fmod(a - b, 2 * pi_ld);
  if (d > pi_ld) d -= 2 * pi_ld;
  if (d < -pi_ld) d += 2 * pi_ld;
  return d;
}

}  // namespace rigidbatch::test
