// Layout conversions (interleaved xyz, 16-byte points, 3xN Eigen, arrays of Eigen::Matrix3) and
// the array-of-structs path of the driver, on every ISA.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <utility>
#include <string>
#include <vector>

#include "rigidbatch/eigen.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/layout.hpp"
#include "rigidbatch/so3.hpp"
#include "support/cloud_tails.hpp"
#include "support/coverage.hpp"
#include "support/op_check.hpp"
#include "support/so3_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Layout : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Layout);

template <class T>
void check_interleaved(const std::string& isa) {
  for (std::size_t stride : {std::size_t(3), std::size_t(4), std::size_t(7)}) {
    for (std::size_t n : driver_sizes<T>(isa)) {
      const auto p = random_points<T>(n, 100, 31 + n);
      // Sentinels in the padding and one struct past the end.
      std::vector<T> aos((n + 1) * stride, T(-99));
      vec3_to_interleaved(p, aos.data(), stride);
      for (std::size_t i = 0; i <= n; ++i)
        for (std::size_t k = 0; k < stride; ++k) {
          const T want = (i < n && k < 3) ? p(i, k) : T(-99);
          ASSERT_EQ(aos[i * stride + k], want) << "stride " << stride << " n " << n << " i " << i << " k " << k;
        }
      vec3_batch<T> back(n);
      vec3_from_interleaved(aos.data(), n, back, stride);
      for (std::size_t k = 0; k < 3; ++k)
        ASSERT_TRUE(same_bits(back.plane(k), p.plane(k), n)) << "stride " << stride << " n " << n;
    }
  }
}
RIGIDBATCH_COVERS(Layout, InterleavedRoundTripsExactly, "copy3");
TEST_P(Layout, InterleavedRoundTripsExactly) {
  check_interleaved<float>(GetParam());
  check_interleaved<double>(GetParam());
}

template <class T>
void check_eigen(const std::string& isa) {
  for (std::size_t n : driver_sizes<T>(isa)) {
    const auto R = random_rotations<T>(n, 40 + n);
    std::vector<Eigen::Matrix<T, 3, 3>> m(n);
    rot3_to_eigen(R, m.data());
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 9; ++k) ASSERT_EQ(m[i](k / 3, k % 3), R(i, k)) << "element " << i;
    rot3_batch<T> back(n);
    rot3_from_eigen(m.data(), n, back);
    for (std::size_t k = 0; k < 9; ++k) ASSERT_TRUE(same_bits(back.plane(k), R.plane(k), n));

    std::vector<T> rows(9 * n);
    rot3_to_row_major(R, rows.data());
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 9; ++k) ASSERT_EQ(rows[9 * i + k], R(i, k));
    rot3_batch<T> back_rows(n);
    rot3_from_row_major(rows.data(), n, back_rows);
    for (std::size_t k = 0; k < 9; ++k) ASSERT_TRUE(same_bits(back_rows.plane(k), R.plane(k), n));

    const auto p = random_points<T>(n, 10, 50 + n);
    cloud3<T> P(3, static_cast<Eigen::Index>(n));
    vec3_to_eigen(p, P);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(P(k, static_cast<Eigen::Index>(i)), p(i, k));
    vec3_batch<T> q(n);
    vec3_from_eigen(P, q);
    for (std::size_t k = 0; k < 3; ++k) ASSERT_TRUE(same_bits(q.plane(k), p.plane(k), n));
  }
}
RIGIDBATCH_COVERS(Layout, EigenRoundTripsExactly, "copy9");
TEST_P(Layout, EigenRoundTripsExactly) {
  check_eigen<float>(GetParam());
  check_eigen<double>(GetParam());
}

// The staged path computes exactly what the SoA path does, out of place and in place.
template <class T>
void check_apply_aos(const std::string& isa) {
  T R[9];
  const auto Rb = random_rotations<T>(1, 60);
  for (int k = 0; k < 9; ++k) R[k] = Rb(0, k);
  for (std::size_t stride : {std::size_t(3), std::size_t(4), std::size_t(6)}) {
    for (std::size_t n : driver_sizes<T>(isa)) {
      const auto p = random_points<T>(n, 100, 61 + n);
      vec3_batch<T> q_soa(n);
      so3_apply(R, p, q_soa);
      std::vector<T> aos(n * stride + 1, T(-5)), out(n * stride + 1, T(-5));
      vec3_to_interleaved(p, aos.data(), stride);
      fill_tails(aos.data(), n, stride);
      so3_apply(R, aos.data(), out.data(), n, stride);
      so3_apply(R, aos.data(), aos.data(), n, stride);  // in place
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 3; ++k) {
          ASSERT_EQ(out[i * stride + k], q_soa(i, k)) << "stride " << stride << " n " << n;
          ASSERT_EQ(aos[i * stride + k], q_soa(i, k)) << "in place, stride " << stride << " n " << n;
        }
      expect_tails_copied(out.data(), n, stride, "so3_apply, out of place");
      expect_tails_copied(aos.data(), n, stride, "so3_apply, in place");
      ASSERT_EQ(out[n * stride], T(-5)) << "wrote past the cloud";
    }
  }
}
TEST_P(Layout, ApplyOnInterleavedCloudsMatchesSoa) {
  check_apply_aos<float>(GetParam());
  check_apply_aos<double>(GetParam());
}

TEST(LayoutArguments, BadStridesAndSizesAreErrors) {
  vec3_batch<float> p(4);
  std::vector<float> xyz(12);
  EXPECT_THROW(vec3_from_interleaved(xyz.data(), 4, p, 2), rigidbatch::error);
  EXPECT_THROW(vec3_from_interleaved(xyz.data(), 3, p), rigidbatch::error);
  EXPECT_THROW(vec3_from_interleaved(nullptr, 4, p), rigidbatch::error);
  cloud3<float> P(3, 5);
  EXPECT_THROW(vec3_to_eigen(p, P), rigidbatch::error);
  // The cloud overlapping the planes it is copied into.
  std::vector<float> big(64);
  vec3_view<float> planes({big.data(), big.data() + 4, big.data() + 8}, 4);
  try {
    vec3_from_interleaved(big.data() + 2, 4, planes);
    ADD_FAILURE() << "no exception";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("vec3_from_interleaved"), std::string::npos) << e.what();
  }
  float R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  // Output one scalar behind the input: neither in place nor disjoint.
  EXPECT_THROW(so3_apply(R, big.data(), big.data() + 1, 4, 3), rigidbatch::error);
}

// A subset of a batch's components is a view into the same planes: the rotation of poses goes
// straight into the SO(3) kernels, and a range outside the view is an error naming 'first'.
TEST(Components, SubsetsOfPlanesAreViewsIntoTheBatch) {
  const std::size_t n = 37;
  pose_batch<double> g(n);
  const auto R = random_rotations<double>(n, 5);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 9; ++k) g(i, k) = R(i, k);
    for (std::size_t k = 9; k < 12; ++k) g(i, k) = double(i) + double(k);
  }
  const rot3_view<double> Rg = components<9>(g, 0);
  const const_vec3_view<double> t = components<3>(static_cast<const pose_batch<double>&>(g), 9);
  ASSERT_EQ(Rg.size, n);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(Rg.plane[k], g.plane(k));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(t(i, 2), double(i) + 11.0);
  vec3_batch<double> phi_g(n), phi_R(n);
  so3_log(Rg, phi_g);
  so3_log(R, phi_R);
  EXPECT_TRUE(bit_identical(phi_g, phi_R));
  const vec3_view<double> tail = components<3>(g.view().subview(30, 7), 9);  // of a view, too
  EXPECT_EQ(tail.size, 7u);
  EXPECT_EQ(tail.plane[0], g.plane(9) + 30);
  try {
    (void)components<3>(g, 10);
    ADD_FAILURE() << "components past the end did not throw";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("'first' is 10"), std::string::npos) << e.what();
  }
  // Element ranges are checked the same way, overflow included.
  EXPECT_EQ(g.view().subview(37, 0).size, 0u);
  for (const auto& [first, count] : {std::pair<std::size_t, std::size_t>{30, 8}, {38, 0}, {1, SIZE_MAX}}) {
    try {
      (void)g.view().subview(first, count);
      ADD_FAILURE() << "subview(" << first << ", " << count << ") of 37 elements did not throw";
    } catch (const rigidbatch::error& e) {
      EXPECT_NE(std::string(e.what()).find("run past the 37 of the view"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace rigidbatch::test
