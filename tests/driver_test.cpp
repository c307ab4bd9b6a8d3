// The shared driver: results independent of thread count and chunking, in-place use, tails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/euler.hpp"
#include "rigidbatch/quat.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/so3.hpp"
#include "support/isa_test.hpp"
#include "support/se3_inputs.hpp"
#include "support/so3_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Driver : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Driver);

template <class T>
void check_thread_counts() {
  // Large and odd: many chunks, a partial last chunk, and a tail inside it.
  const std::size_t n = 1000003;
  const auto phi = random_rotation_vectors<T>(n, 10 * pi_ld, 21);
  rot3_batch<T> one(n);
  set_num_threads(1);
  so3_exp(phi, one);
  for (int threads : {2, 3, 8}) {
    set_num_threads(threads);
    rot3_batch<T> many(n);
    so3_exp(phi, many);
    EXPECT_TRUE(bit_identical(one, many)) << threads << " threads";
    vec3_batch<T> log1(n), logn(n);
    so3_log(one, logn);
    set_num_threads(1);
    so3_log(one, log1);
    EXPECT_TRUE(bit_identical(log1, logn)) << "so3_log, " << threads << " threads";
  }
  set_num_threads(0);
}
TEST_P(Driver, ResultsDoNotDependOnThreadCount) {
  check_thread_counts<float>();
  check_thread_counts<double>();
}

// Large outputs are written with streaming stores, small ones with normal stores: same values.
template <class T>
void check_streaming_matches_normal_stores() {
  const std::size_t n = 1000003, piece = 50000;  // 36 MB of output in one call, 1.8 MB per piece
  const auto phi = random_rotation_vectors<T>(n, pi_ld, 26);
  rot3_batch<T> whole(n), pieces(n);
  so3_exp(phi, whole);
  for (std::size_t first = 0; first < n; first += piece) {
    const std::size_t m = std::min(piece, n - first);
    so3_exp(const_vec3_view<T>(phi.view()).subview(first, m), pieces.view().subview(first, m));
  }
  EXPECT_TRUE(bit_identical(whole, pieces));
}
TEST_P(Driver, StreamingStoresGiveTheSameResult) {
  check_streaming_matches_normal_stores<float>();
  check_streaming_matches_normal_stores<double>();
}

// An element's result does not depend on where it sits: in a full register, in the tail, in a
// batch of one.
template <class T>
void check_position_independence(const std::string& isa) {
  const std::size_t w = register_width<T>(isa);
  const auto phi = random_rotation_vectors<T>(3 * w + 3, pi_ld, 22);
  rot3_batch<T> all(phi.size());
  so3_exp(phi, all);
  for (std::size_t i = 0; i < phi.size(); ++i) {
    vec3_batch<T> single(1);
    for (int k = 0; k < 3; ++k) single(0, k) = phi(i, k);
    rot3_batch<T> R(1);
    so3_exp(single, R);
    for (int k = 0; k < 9; ++k) ASSERT_EQ(R(0, k), all(i, k)) << "element " << i;
  }
}
TEST_P(Driver, ElementResultDoesNotDependOnPosition) {
  check_position_independence<float>(GetParam());
  check_position_independence<double>(GetParam());
}

// Views over the middle of a larger allocation: nothing outside [first, first + n) is touched.
template <class T>
void check_no_access_outside(const std::string& isa) {
  const std::size_t w = register_width<T>(isa);
  for (std::size_t n : {std::size_t(1), w - 1, w + 1, 5 * w + 3}) {
    const auto phi = random_rotation_vectors<T>(n + 2, pi_ld, 23);
    rot3_batch<T> R(n + 2);
    for (std::size_t k = 0; k < 9; ++k)
      for (std::size_t i = 0; i < n + 2; ++i) R(i, k) = T(-7);
    const_vec3_view<T> in = const_vec3_view<T>(phi.view()).subview(1, n);
    so3_exp(in, R.view().subview(1, n));
    for (std::size_t k = 0; k < 9; ++k) {
      EXPECT_EQ(R(0, k), T(-7)) << "wrote before the batch, n = " << n;
      EXPECT_EQ(R(n + 1, k), T(-7)) << "wrote after the batch, n = " << n;
    }
  }
}
TEST_P(Driver, TailStaysInsideTheBatch) {
  check_no_access_outside<float>(GetParam());
  check_no_access_outside<double>(GetParam());
}

// In place: an output plane that is exactly an input plane.
template <class T>
void check_in_place() {
  const std::size_t n = 100003;
  const auto R = random_rotations<T>(n, 24);
  rot3_batch<T> out(n), inplace = R;
  so3_inverse(R, out);
  so3_inverse(inplace, inplace);
  EXPECT_TRUE(bit_identical(out, inplace)) << "so3_inverse in place";

  const auto p = random_points<T>(n, 5, 25);
  vec3_batch<T> q(n), q_inplace = p;
  so3_apply(R, p, q);
  so3_apply(R, q_inplace, q_inplace);
  EXPECT_TRUE(bit_identical(q, q_inplace)) << "so3_apply in place";

  // The output's planes may be the input's planes in another order: writing x to plane 2 and z
  // to plane 0 swaps them.
  vec3_batch<T> swapped = p;
  vec3_view<T> v = swapped.view();
  std::swap(v.plane[0], v.plane[2]);
  T R0[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  so3_apply(R0, swapped, v);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(swapped(i, 0), p(i, 2));
    ASSERT_EQ(swapped(i, 1), p(i, 1));
    ASSERT_EQ(swapped(i, 2), p(i, 0));
  }
}
TEST_P(Driver, InPlaceUseGivesTheSameResult) {
  check_in_place<float>();
  check_in_place<double>();
}

// The kernels' fused multiply-adds are the ones written, on every ISA that has them (xsimd 8.1's
// AVX-512 fma is a plain x * y + z that the compiler may fuse around the other product), and a
// separate multiply and add where there is no FMA: so3_apply is fma(R0, x, fma(R1, y, R2 * z)).
template <class T>
void check_fma_order(const std::string& isa) {
  const bool fused = isa == "avx2" || isa == "avx512";
  const std::size_t n = 4099;
  const auto R = random_rotations<T>(1, 31);
  const auto p = random_points<T>(n, 1e3, 32);
  T A[9];
  for (int k = 0; k < 9; ++k) A[k] = R(0, k);
  vec3_batch<T> q(n);
  so3_apply(A, p, q);
  std::size_t differs_from_unfused = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r) {
      const T x = p(i, 0), y = p(i, 1), z = p(i, 2);
      const T a = A[3 * r], b = A[3 * r + 1], c = A[3 * r + 2];
      const T want_fused = std::fma(a, x, std::fma(b, y, c * z));
      volatile T cz = c * z, by = b * y, ax = a * x;  // each product rounded on its own
      volatile T inner = by + cz;
      const T want_unfused = ax + inner;
      const T want = fused ? want_fused : want_unfused;
      ASSERT_TRUE(std::memcmp(&q(i, r), &want, sizeof(T)) == 0) << isa << " point " << i << " row " << r;
      differs_from_unfused += want_fused != want_unfused;
    }
  // The check can tell the orders apart: on random data many results differ in the last bit.
  EXPECT_GT(differs_from_unfused, n / 10);
}
TEST_P(Driver, FusedMultiplyAddsAreTheOnesWritten) {
  check_fma_order<float>(GetParam());
  check_fma_order<double>(GetParam());
}

// With every fused multiply-add the one written, AVX2 and AVX-512 compute the same bits: the
// same formulas in the same order, only the register width differs. That holds beyond theta =
// pi too (angles up to 10 pi, and exactly 2 pi, 3 pi and 10 pi), where the angle is reduced
// lane by lane by the library's own reduction (xsimd's sincos differed between the two there).
template <class T>
void check_avx2_matches_avx512() {
  const std::size_t n = 4099;
  auto phi = random_rotation_vectors<T>(n, 10 * pi_ld, 41);
  auto xi = random_twists<T>(n, 10 * pi_ld, 42);
  const ld multiples[3] = {2, 3, 10};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const std::size_t e = 3 * i + axis;
      for (std::size_t k = 0; k < 3; ++k) phi(e, k) = xi(e, 3 + k) = k == axis ? T(multiples[i] * pi_ld) : T(0);
    }
  const auto R = random_rotations<T>(n, 43);
  const auto g = random_poses<T>(n, 44);
  struct results {
    rot3_batch<T> R;
    vec3_batch<T> phi, zyx;
    pose_batch<T> g;
    twist_batch<T> xi;
    quat_batch<T> q;
  };
  results r[2];
  const char* isas[2] = {"avx2", "avx512"};
  for (int j = 0; j < 2; ++j) {
    force_isa(isas[j]);
    r[j] = {rot3_batch<T>(n), vec3_batch<T>(n), vec3_batch<T>(n), pose_batch<T>(n), twist_batch<T>(n), quat_batch<T>(n)};
    so3_exp(phi, r[j].R);
    so3_log(R, r[j].phi);
    rot3_to_euler_zyx(R, r[j].zyx);
    se3_exp(xi, r[j].g);
    se3_log(g, r[j].xi);
    rot3_to_quat(R, r[j].q);
  }
  reset_isa();
  EXPECT_TRUE(bit_identical(r[0].R, r[1].R)) << "so3_exp";
  EXPECT_TRUE(bit_identical(r[0].phi, r[1].phi)) << "so3_log";
  EXPECT_TRUE(bit_identical(r[0].zyx, r[1].zyx)) << "rot3_to_euler_zyx";
  EXPECT_TRUE(bit_identical(r[0].g, r[1].g)) << "se3_exp";
  EXPECT_TRUE(bit_identical(r[0].xi, r[1].xi)) << "se3_log";
  EXPECT_TRUE(bit_identical(r[0].q, r[1].q)) << "rot3_to_quat";
}
TEST(Isas, Avx2AndAvx512GiveTheSameBits) {
  const auto isas = available_isas();
  for (const char* isa : {"avx2", "avx512"})
    if (std::find(isas.begin(), isas.end(), isa) == isas.end()) GTEST_SKIP() << "no " << isa << " here or in this build";
  check_avx2_matches_avx512<float>();
  check_avx2_matches_avx512<double>();
}

}  // namespace
}  // namespace rigidbatch::test
