// Point clouds as arrays of structs (packed xyz, 16-byte points, 3xN Eigen) transformed by one
// pose or rotation: bit-identical to the SoA kernels, in place, the scalars after x y z of each
// point copied from input to output, on every ISA.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include "rigidbatch/cloud.hpp"
#include "rigidbatch/eigen.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/layout.hpp"
#include "rigidbatch/se3.hpp"
#include "support/cloud_tails.hpp"
#include "support/op_check.hpp"
#include "support/so3_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Cloud : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Cloud);

template <class T>
void pose12(T (&g)[12], std::uint64_t seed) {
  const auto R = random_rotations<T>(1, seed);
  const auto p = random_points<T>(1, 100, seed + 1);
  for (int k = 0; k < 9; ++k) g[k] = R(0, k);
  for (int k = 0; k < 3; ++k) g[9 + k] = p(0, k);
}

template <class T>
void check_strided(const std::string& isa) {
  T g[12];
  pose12(g, 70);
  // 4: in the cloud's own layout (staged on SSE); 5: staged, its tails copied after.
  for (std::size_t stride : {std::size_t(3), std::size_t(4), std::size_t(5)}) {
    for (std::size_t n : driver_sizes<T>(isa)) {
      const auto p = random_points<T>(n, 1e3, 71 + n);
      vec3_batch<T> want(n);
      se3_transform_points(g, p, want);
      std::vector<T> in(n * stride + 1, T(-3)), out(n * stride + 1, T(-3));
      vec3_to_interleaved(p, in.data(), stride);
      fill_tails(in.data(), n, stride);
      se3_transform_points(g, in.data(), out.data(), n, stride);
      se3_transform_points(g, in.data(), in.data(), n, stride);  // in place
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 3; ++k) {
          ASSERT_EQ(out[i * stride + k], want(i, k)) << "stride " << stride << " n " << n << " i " << i;
          ASSERT_EQ(in[i * stride + k], want(i, k)) << "in place, stride " << stride << " n " << n;
        }
      expect_tails_copied(out.data(), n, stride, "out of place");
      expect_tails_copied(in.data(), n, stride, "in place");
      ASSERT_EQ(out[n * stride], T(-3)) << "wrote past the cloud";
    }
  }
}
TEST_P(Cloud, StridedCloudsMatchSoaBitForBit) {
  check_strided<float>(GetParam());
  check_strided<double>(GetParam());
}

// A cloud large enough (12 MB of output in float) that the driver streams its packed xyz output
// out of L1 tiles with non-temporal stores; the array starts 64-byte aligned, as they require.
template <class T>
void check_streamed_cloud() {
  T g[12];
  pose12(g, 90);
  const std::size_t n = std::size_t(1) << 20;
  const auto p = random_points<T>(n, 10, 91);
  vec3_batch<T> want(n);
  se3_transform_points(g, p, want);
  struct aligned_delete {
    void operator()(T* q) const { ::operator delete[](q, std::align_val_t(64)); }
  };
  std::unique_ptr<T[], aligned_delete> in(new (std::align_val_t(64)) T[3 * n]);
  std::unique_ptr<T[], aligned_delete> out(new (std::align_val_t(64)) T[3 * n]);
  vec3_to_interleaved(p, in.get());
  se3_transform_points(g, in.get(), out.get(), n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) ASSERT_EQ(out[3 * i + k], want(i, k)) << "point " << i;
}
TEST_P(Cloud, LargeAlignedCloudsAreStreamedCorrectly) {
  check_streamed_cloud<float>();
  check_streamed_cloud<double>();
}

template <class T>
void check_eigen_cloud() {
  T g[12];
  pose12(g, 80);
  const std::size_t n = large_odd_size;
  const auto p = random_points<T>(n, 10, 81);
  cloud3<T> P(3, static_cast<Eigen::Index>(n)), Q(3, static_cast<Eigen::Index>(n));
  vec3_to_eigen(p, P);
  se3_transform_points(g, P, Q);
  vec3_batch<T> want(n);
  se3_transform_points(g, p, want);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(Q(k, static_cast<Eigen::Index>(i)), want(i, k));
  se3_transform_points(g, P, P);  // in place
  EXPECT_TRUE(P == Q);
  T R[9];
  for (int k = 0; k < 9; ++k) R[k] = g[k];
  so3_apply(R, Q, Q);
  vec3_batch<T> rotated(n);
  so3_apply(R, want, rotated);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(Q(k, static_cast<Eigen::Index>(i)), rotated(i, k)) << i << " " << k << " " << sizeof(T);
}
TEST_P(Cloud, EigenCloudsMatchSoaBitForBit) {
  check_eigen_cloud<float>();
  check_eigen_cloud<double>();
}
// Large clouds at every scalar offset from a 64-byte boundary: the driver streams from the first
// register-aligned struct on, and everything before it goes through the staged path.
template <class T>
void check_misaligned_large_cloud(std::size_t stride) {
  T g[12];
  pose12(g, 95);
  const std::size_t n = (std::size_t(1) << 20) + 7;
  const auto p = random_points<T>(n, 10, 96);
  vec3_batch<T> want(n);
  se3_transform_points(g, p, want);
  std::vector<T> in(n * stride + 16), out(n * stride + 16);
  for (std::size_t offset : {std::size_t(1), std::size_t(2), std::size_t(3)}) {
    T* pi = in.data() + offset;
    T* po = out.data() + offset;
    vec3_to_interleaved(p, pi, stride);
    fill_tails(pi, n, stride);
    se3_transform_points(g, pi, po, n, stride);  // streamed: whole points, padding included
    se3_transform_points(g, pi, pi, n, stride);  // in place
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        ASSERT_EQ(po[i * stride + k], want(i, k)) << "offset " << offset << " stride " << stride << " point " << i;
        ASSERT_EQ(pi[i * stride + k], want(i, k)) << "in place, offset " << offset << " point " << i;
      }
    expect_tails_copied(po, n, stride, "large, out of place");
    expect_tails_copied(pi, n, stride, "large, in place");
  }
}
TEST_P(Cloud, LargeMisalignedCloudsMatchSoa) {
  for (std::size_t stride : {std::size_t(3), std::size_t(4)}) {
    check_misaligned_large_cloud<float>(stride);
    check_misaligned_large_cloud<double>(stride);
  }
}

// A NaN or Inf in one point (or NaN in a point's padding) changes no other point: clouds are
// computed in their own layout, where a register holds parts of neighbouring points.
template <class T>
void check_nonfinite_isolation(const std::string& isa) {
  T g[12];
  pose12(g, 97);
  const std::size_t n = 3 * register_width<T>(isa) + 41;
  const auto p = random_points<T>(n, 10, 98);
  vec3_batch<T> want(n);
  se3_transform_points(g, p, want);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (std::size_t stride : {std::size_t(3), std::size_t(4)}) {
    for (std::size_t bad = 0; bad < n; bad += 5) {
      std::vector<T> in(n * stride, nan), out(n * stride, T(0));
      vec3_to_interleaved(p, in.data(), stride);  // padding stays NaN
      in[bad * stride + bad % 3] = bad % 2 ? nan : inf;
      se3_transform_points(g, in.data(), out.data(), n, stride);
      for (std::size_t i = 0; i < n; ++i) {
        if (i == bad) {
          for (std::size_t k = 0; k < 3; ++k) EXPECT_FALSE(std::isfinite(out[i * stride + k])) << "bad point " << i;
          continue;
        }
        for (std::size_t k = 0; k < 3; ++k)
          ASSERT_EQ(out[i * stride + k], want(i, k)) << "stride " << stride << " bad " << bad << " point " << i;
        if (stride == 4) {
          ASSERT_TRUE(std::isnan(out[i * stride + 3])) << "NaN padding copied, point " << i;
        }
      }
    }
  }
}
TEST_P(Cloud, NonFinitePointsDoNotLeakIntoNeighbours) {
  check_nonfinite_isolation<float>(GetParam());
  check_nonfinite_isolation<double>(GetParam());
}


TEST(CloudArguments, BadCallsAreErrors) {
  float g[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  std::vector<float> a(40);
  EXPECT_THROW(se3_transform_points(g, a.data(), a.data(), 10, 2), rigidbatch::error);
  EXPECT_THROW(se3_transform_points(g, nullptr, a.data(), 10), rigidbatch::error);
  EXPECT_THROW(se3_transform_points(g, a.data(), a.data() + 3, 10), rigidbatch::error);  // one point off
  EXPECT_NO_THROW(se3_transform_points(g, nullptr, nullptr, 0));
  cloud3<float> P(3, 4), Q(3, 5);
  EXPECT_THROW(se3_transform_points(g, P, Q), rigidbatch::error);
}

}  // namespace
}  // namespace rigidbatch::test
