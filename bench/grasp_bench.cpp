// Grasp map rows: the net wrench of k = 1..8 contacts over 16 Ki grasps, with per-grasp contact
// poses (grasp_wrench_<k>) and one fixed set of poses (grasp_wrench_fixed_<k>), beside the scalar
// reference and the Eigen loop a user would write: per contact, f = R f_c and tau = p x f + R tau_c
// on Matrix3 / Vector3 (the block form of Ad_{g^-1}^T, cheaper than the 6x6 product).
#include <Eigen/Geometry>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "rigidbatch/grasp.hpp"
#include "rigidbatch/reference/grasp.hpp"
#include "support/aos_loop.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

constexpr std::size_t grasp_rows_size = 16384;

template <class T> using V6 = Eigen::Matrix<T, 6, 1>;

// k contacts as a user holds them: rotations and points of the contact frames, and the wrenches.
template <class T, std::size_t k>
struct eigen_grasp {
  std::array<M3<T>, k> R;
  std::array<V3<T>, k> p;
  std::array<V6<T>, k> F;
};

template <class T, std::size_t k>
V6<T> eigen_net_wrench(const std::array<M3<T>, k>& R, const std::array<V3<T>, k>& p, const std::array<V6<T>, k>& F) {
  // Sums element by element: GCC 12 warns (array-bounds) on Eigen's packet adds of Vector3f here.
  T sum[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t c = 0; c < k; ++c) {
    const V3<T> fc = R[c] * V3<T>(F[c](0), F[c](1), F[c](2));
    const V3<T> tc = p[c].cross(fc) + R[c] * V3<T>(F[c](3), F[c](4), F[c](5));
    for (int m = 0; m < 3; ++m) sum[m] += fc(m), sum[3 + m] += tc(m);
  }
  V6<T> out;
  for (int m = 0; m < 6; ++m) out(m) = sum[m];
  return out;
}

// Contact poses: random rotations, points within 0.1 m of the object origin (a hand-sized grasp);
// wrenches uniform in [-10, 10].
template <class T, std::size_t k>
soa_batch<T, 12 * k> random_contact_poses(std::size_t n, std::uint64_t seed) {
  soa_batch<T, 12 * k> g(n);
  const auto p = random_points<T>(n * k, seed, 0.1);
  const auto R = random_rotations<T>(n * k, seed + 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < k; ++c) {
      for (std::size_t m = 0; m < 9; ++m) g(i, 12 * c + m) = R(k * i + c, m);
      for (std::size_t m = 0; m < 3; ++m) g(i, 12 * c + 9 + m) = p(k * i + c, m);
    }
  return g;
}
template <class T, std::size_t K>
soa_batch<T, K> random_wrenches(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-10, 10);
  soa_batch<T, K> F(n);
  for (std::size_t m = 0; m < K; ++m)
    for (std::size_t i = 0; i < n; ++i) F(i, m) = static_cast<T>(u(g));
  return F;
}

template <class T, std::size_t K>
reference::Pose<T> pose_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first) {
  return {mat3_at(b, i, first), vec3_at(b, i, first + 9)};
}
template <class T, std::size_t K>
V6<T> vec6_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first) {
  V6<T> x;
  for (int m = 0; m < 6; ++m) x(m) = b(i, first + m);
  return x;
}
template <class T>
void put_wrench(soa_batch<T, 6>& out, std::size_t i, const V6<T>& F) {
  for (int m = 0; m < 6; ++m) out(i, m) = F(m);
}

// Per-grasp contact poses: the input is the 12 k pose planes, then the 6 k wrench planes.
template <class T, std::size_t k>
void register_grasp_rows() {
  constexpr std::size_t KI = 18 * k;
  soa_op<T, KI, 6> op;
  op.name = "grasp_wrench_" + std::to_string(k);
  op.sizes = {grasp_rows_size};
  op.floors = false;
  op.make_input = [](std::size_t n, std::uint64_t seed) {
    const auto g = random_contact_poses<T, k>(n, seed);
    const auto F = random_wrenches<T, 6 * k>(n, seed + 2);
    soa_batch<T, KI> in(n);
    for (std::size_t m = 0; m < 12 * k; ++m) std::copy(g.plane(m), g.plane(m) + n, in.plane(m));
    for (std::size_t m = 0; m < 6 * k; ++m) std::copy(F.plane(m), F.plane(m) + n, in.plane(12 * k + m));
    return in;
  };
  op.rigidbatch = [](const auto& in, auto& out) {
    grasp_wrench(components<12 * k>(in.view(), 0), components<6 * k>(in.view(), 12 * k), out);
  };
  op.reference = [](const auto& in, auto& out) {
    // The contact lists are allocated once, outside the loop: the row times the reference's
    // arithmetic, not a heap allocation per grasp.
    std::vector<reference::Pose<T>> g(k);
    std::vector<V6<T>> F(k);
    for (std::size_t i = 0; i < in.size(); ++i) {
      for (std::size_t c = 0; c < k; ++c) g[c] = pose_at(in, i, 12 * c), F[c] = vec6_at(in, i, 12 * k + 6 * c);
      put_wrench(out, i, reference::grasp_wrench(g, F));
    }
  };
  op.eigen = [](const auto& in) {
    std::vector<eigen_grasp<T, k>> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
      for (std::size_t c = 0; c < k; ++c) {
        v[i].R[c] = mat3_at(in, i, 12 * c);
        v[i].p[c] = vec3_at(in, i, 12 * c + 9);
        v[i].F[c] = vec6_at(in, i, 12 * k + 6 * c);
      }
    return aos_loop<T, 6, eigen_grasp<T, k>, V6<T>>(
        std::move(v), [](const eigen_grasp<T, k>& x) { return eigen_net_wrench<T, k>(x.R, x.p, x.F); }, put_wrench<T>);
  };
  register_op(op);
}

// One fixed set of contact poses for every grasp: the input is the 6 k wrench planes.
template <class T, std::size_t k>
struct fixed_poses {
  T g[12 * k] = {};
  std::array<M3<T>, k> R;
  std::array<V3<T>, k> p;
  std::vector<reference::Pose<T>> ref;
  static const fixed_poses& get() {
    static const fixed_poses f = [] {
      fixed_poses x;
      const auto b = random_contact_poses<T, k>(1, 500 + k);
      for (std::size_t m = 0; m < 12 * k; ++m) x.g[m] = b(0, m);
      for (std::size_t c = 0; c < k; ++c) {
        x.R[c] = mat3_at(b, 0, 12 * c);
        x.p[c] = vec3_at(b, 0, 12 * c + 9);
        x.ref.push_back(pose_at(b, 0, 12 * c));
      }
      return x;
    }();
    return f;
  }
};

template <class T, std::size_t k>
void register_fixed_grasp_rows() {
  constexpr std::size_t KI = 6 * k;
  soa_op<T, KI, 6> op;
  op.name = "grasp_wrench_fixed_" + std::to_string(k);
  op.sizes = {grasp_rows_size};
  op.floors = false;
  op.make_input = [](std::size_t n, std::uint64_t seed) { return random_wrenches<T, KI>(n, seed); };
  op.rigidbatch = [](const auto& in, auto& out) {
    grasp_wrench(fixed_poses<T, k>::get().g, in, out);
  };
  op.reference = [](const auto& in, auto& out) {
    const auto& f = fixed_poses<T, k>::get();
    std::vector<V6<T>> F(k);
    for (std::size_t i = 0; i < in.size(); ++i) {
      for (std::size_t c = 0; c < k; ++c) F[c] = vec6_at(in, i, 6 * c);
      put_wrench(out, i, reference::grasp_wrench(f.ref, F));
    }
  };
  op.eigen = [](const auto& in) {
    using W = std::array<V6<T>, k>;
    std::vector<W> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
      for (std::size_t c = 0; c < k; ++c) v[i][c] = vec6_at(in, i, 6 * c);
    const auto& f = fixed_poses<T, k>::get();
    const auto R = f.R;
    const auto p = f.p;
    return aos_loop<T, 6, W, V6<T>>(
        std::move(v), [R, p](const W& F) { return eigen_net_wrench<T, k>(R, p, F); }, put_wrench<T>);
  };
  register_op(op);
}

template <class T, std::size_t... k>
void register_every_contact_count(std::index_sequence<k...>) {
  (register_grasp_rows<T, k + 1>(), ...);
  (register_fixed_grasp_rows<T, k + 1>(), ...);
}

}  // namespace

RIGIDBATCH_BENCHMARKS(grasp) {
  register_every_contact_count<float>(std::make_index_sequence<8>());
  register_every_contact_count<double>(std::make_index_sequence<8>());
}

}  // namespace rigidbatch::bench
