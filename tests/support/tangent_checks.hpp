#pragma once
// Checks shared by the tangent-space tests: 6x6 matrices of element values, the per-component
// scales of SE(3) Jacobians, comparisons whose reference uses the kernel's own outputs, and inputs
// with the edges first.
#include <algorithm>
#include <initializer_list>
#include <string>

#include "rigidbatch/reference/tangent.hpp"
#include "support/op_check.hpp"
#include "support/se3_inputs.hpp"
#include "support/tangent_inputs.hpp"

namespace rigidbatch::test {

using M6 = ref::Mat6<ld>;
template <std::size_t K>
M6 mat6_of(const values<K>& v, std::size_t first = 0) {
  M6 M;
  for (int k = 0; k < 36; ++k) M(k / 6, k % 6) = v[first + k];
  return M;
}
inline values<36> matrix_values(const M6& M) {
  values<36> v;
  for (int k = 0; k < 36; ++k) v[k] = M(k / 6, k % 6);
  return v;
}

// The SO(3) blocks are unit-scale; the upper-right block rounds relative to the size of its
// entries (|rho| for Q, up to |A^{-1}|^2 |rho| ~ 7 |rho| for the inverses' -A^{-1} Q A^{-1}).
inline ld se3_jacobian_scale(const values<6>& x, const values<36>& want, std::size_t k) {
  if (k / 6 >= 3 || k % 6 < 3) return 1;
  ld size = std::max(ld(1), norm_of(x, 0, 3));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 3; j < 6; ++j) size = std::max(size, std::fabs(want[6 * i + j]));
  return size;
}

// Max over elements and components of |got - want| / scale, where want(x, y) may use the element's
// own outputs y: the Jacobians of minus and of the between residual are compared with the
// reference's Jacobians at the tangent the kernel returned, so that the log's rounding (checked
// on its own) does not count twice.
template <class T, std::size_t KO, std::size_t KI, class Kernel, class Want, class Scale>
void expect_outputs_at_driver_sizes(const std::string& isa, const soa_batch<T, KI>& in, Kernel kernel, Want want,
                                    Scale scale, ld bnd) {
  for (std::size_t n : driver_sizes<T>(isa)) {
    const auto x = prefix(in, n);
    soa_batch<T, KO> out(n);
    kernel(x, out);
    worst_case w;
    for (std::size_t i = 0; i < n; ++i) {
      const values<KI> xi = element(x, i);
      const values<KO> yi = element(out, i), wi = want(xi, yi);
      for (std::size_t k = 0; k < KO; ++k) {
        const ld e = std::fabs(yi[k] - wi[k]) / scale(xi, wi, k);
        if (!(e <= w.error)) w = {std::isnan(e) ? ld(INFINITY) : e, i, k, yi[k], wi[k]};
      }
    }
    log_accuracy<T>("size-" + std::to_string(n), w.error);
    EXPECT_LE(w.error, bnd) << "size " << n << ": " << w.describe();
  }
}

template <std::size_t K, int N>
void put(values<K>& v, std::size_t first, const Eigen::Matrix<ld, N, N>& M) {
  for (int k = 0; k < N * N; ++k) v[first + k] = M(k / N, k % N);
}
template <std::size_t K, int N>
void put(values<K>& v, std::size_t first, const Eigen::Matrix<ld, N, 1>& x) {
  for (int k = 0; k < N; ++k) v[first + k] = x(k);
}
template <std::size_t K>
void put(values<K>& v, std::size_t first, const Pose& g) {
  put(v, first, ref::Mat3<ld>(g.R));
  put(v, first + 9, ref::Vec3<ld>(g.p));
}

// Planes [first, first + K2) of a batch, copied into a batch of their own.
template <class T, std::size_t K2, std::size_t K>
soa_batch<T, K2> components_batch(const soa_batch<T, K>& b, std::size_t first) {
  soa_batch<T, K2> c(b.size());
  for (std::size_t k = 0; k < K2; ++k) std::copy(b.plane(first + k), b.plane(first + k) + b.size(), c.plane(k));
  return c;
}

// Tangents with t <= 3: minus and the between residual come back through log, which is two-valued
// at t = pi; the Jacobians there would depend on which sign the rounding picks.
// Edge cases first when n leaves room for random ones after them.
template <class T>
soa_batch<T, 3> tangent_inputs(std::size_t n, std::uint64_t seed) {
  std::vector<ref::Vec3<ld>> edges;
  for (const ref::Vec3<ld>& phi : jacobian_edge_rotation_vectors())
    if (phi.norm() <= 3) edges.push_back(phi);
  if (n < 2 * edges.size()) return random_rotation_vectors<T>(n, 3, seed);
  return concat(to_batch<T>(edges), random_rotation_vectors<T>(n - edges.size(), 3, seed));
}
template <class T>
soa_batch<T, 12> pose_inputs(std::size_t n, std::uint64_t seed) {
  const auto edges = edge_poses();
  if (n < 2 * edges.size()) return random_poses<T>(n, seed);
  return concat(batch_of<T, 12>(edges), random_poses<T>(n - edges.size(), seed));
}
template <class T>
soa_batch<T, 9> rotation_inputs(std::size_t n, std::uint64_t seed) {
  return components_batch<T, 9>(pose_inputs<T>(n, seed), 0);
}

// The Jacobians of plus and minus are the SO(3) or SE(3) Jacobians and adjoints:
// unit-scale SO(3) entries; SE(3) upper-right blocks relative to their size (se3_jacobian_scale).
inline ld block_scale(const values<6>& x, const ld* want36, std::size_t k) {
  values<36> w;
  std::copy(want36, want36 + 36, w.begin());
  return se3_jacobian_scale(x, w, k);
}

// The size of the translations that went into a pose output or a log: the rounding is relative to it.
template <std::size_t K>
ld translations(const values<K>& x, std::initializer_list<std::size_t> firsts) {
  ld s = 0;
  for (std::size_t f : firsts) s += norm_of(x, f, 3);
  return s;
}

// Z, Xi, Xj with Xj = Xi Z exp(e) for a small-to-moderate error e (t <= 3): the residual is e.
template <class T>
soa_batch<T, 36> between_inputs(std::size_t n, std::uint64_t seed) {
  const auto Z = pose_inputs<T>(n, seed), Xi = random_poses<T>(n, seed + 1);
  const auto e_phi = tangent_inputs<T>(n, seed + 2);
  const auto e_rho = random_points<T>(n, 10, seed + 3);
  soa_batch<T, 12> Xj(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec6 e;
    e << vec3_of(element(e_rho, i)), vec3_of(element(e_phi, i));
    const Pose xz = ref::se3_compose(pose_of(element(Xi, i)), pose_of(element(Z, i)));
    set_element(Xj, i, values_of(ref::se3_rplus(xz, e)));
  }
  return join(join(Z, Xi), Xj);
}

}  // namespace rigidbatch::test
