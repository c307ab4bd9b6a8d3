// Whitened between factors (so3_between_whitened, se3_between_whitened): r_w = L r, J_w = L J on
// every ISA, per factor and shared, against the unwhitened kernel times L and against the
// long-double reference.
#include <gtest/gtest.h>

#include "rigidbatch/tangent.hpp"
#include "support/coverage.hpp"
#include "support/tangent_checks.hpp"

namespace rigidbatch::test {
namespace {

class TangentWhitening : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(TangentWhitening);

template <class T> constexpr ld bound = unit_bound<T>();
using M3 = ref::Mat3<ld>;

// Square-root information matrices N x N, row-major, by lane: the identity, an upper-triangular
// Cholesky factor (diagonal in [0.5, 10], above it in [-5, 5]), a full matrix (entries in [-10, 10]).
template <class T, int N>
soa_batch<T, N * N> roots(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  soa_batch<T, N * N> L(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b) {
        ld v = a == b ? 1 : 0;
        if (i % 3 == 1) v = a == b ? r.uniform(0.5L, 10) : a < b ? r.uniform(-5, 5) : 0;
        if (i % 3 == 2) v = r.uniform(-10, 10);
        L(i, N * a + b) = static_cast<T>(v);
      }
  return L;
}

// Entry (i, j) of L x (N x M) against sum_m L_im x_mj in long double of the unwhitened kernel's x:
// the kernel's N-term fma chain rounds by at most N u sum_m |L_im| |x_mj| (N = 6: 3.6e-7 in
// float, 6.7e-16 in double, within the unit bound relative to that sum).
template <int N, int M, std::size_t K>
void worst_product(const values<K>& L, const ld* x, const ld* got, ld& worst) {
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < M; ++j) {
      ld want = 0, size = 0;
      for (int m = 0; m < N; ++m) {
        want += L[N * i + m] * x[M * m + j];
        size += std::fabs(L[N * i + m] * x[M * m + j]);
      }
      const ld e = std::fabs(got[M * i + j] - want) / std::max(size, ld(1e-300L));
      if (!(e <= worst)) worst = std::isnan(e) ? ld(INFINITY) : e;
    }
}

template <class T, std::size_t K>
std::size_t differing(const soa_batch<T, K>& a, const soa_batch<T, K>& b) {
  std::size_t d = 0;
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t i = 0; i < a.size(); ++i) d += !(a(i, k) == b(i, k));
  return d;
}

template <class T>
void check_se3_whitening(const std::string& isa) {
  const auto in = between_inputs<T>(large_odd_size, 80);
  const auto L = roots<T, 6>(in.size(), 81);
  for (std::size_t n : driver_sizes<T>(isa)) {
    const auto x = prefix(in, n);
    const auto l = prefix(L, n);
    const auto Z = components_batch<T, 12>(x, 0), Xi = components_batch<T, 12>(x, 12), Xj = components_batch<T, 12>(x, 24);
    twist_batch<T> r(n), rw(n);
    mat6_batch<T> Ji(n), Jj(n), Jwi(n), Jwj(n);
    se3_between(Z, Xi, Xj, r, Ji, Jj);
    se3_between_whitened(Z, Xi, Xj, l, rw, Jwi, Jwj);
    ld kernel = 0, reference = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const values<36> Li = element(l, i);
      const values<6> ri = element(r, i), rwi = element(rw, i);
      const values<36> ji = element(Ji, i), jj = element(Jj, i), jwi = element(Jwi, i), jwj = element(Jwj, i);
      worst_product<6, 1>(Li, ri.data(), rwi.data(), kernel);
      worst_product<6, 6>(Li, ji.data(), jwi.data(), kernel);
      worst_product<6, 6>(Li, jj.data(), jwj.data(), kernel);
      // The reference whitened: L times the reference's residual and Jacobians. Their entries
      // round relative to the poses' translations (the between test's scales): relative to
      // max(1, translations) times the row sum of |L|, 16 bounds for the log's rounding carried
      // into the Jacobians.
      const values<36> v = element(x, i);
      const auto f = ref::se3_between(pose_of(v), pose_of(v, 12), pose_of(v, 24));
      const M6 Lm = mat6_of(Li);
      const Vec6 want_r = Lm * f.r;
      const M6 want_i = Lm * f.J_i, want_j = Lm * f.J_j;
      const ld size = std::max(ld(1), translations(v, {9, 21, 33}));
      for (int a = 0; a < 6; ++a) {
        const ld row = Lm.row(a).cwiseAbs().sum() * size;
        ld e = std::fabs(rwi[a] - want_r(a));
        for (int b = 0; b < 6; ++b)
          e = std::max({e, std::fabs(jwi[6 * a + b] - want_i(a, b)), std::fabs(jwj[6 * a + b] - want_j(a, b))});
        reference = std::max(reference, std::isnan(e) ? ld(INFINITY) : e / std::max(row, ld(1e-300L)));
      }
    }
    log_accuracy<T>("size-" + std::to_string(n), reference);
    EXPECT_LE(kernel, bound<T>) << "size " << n << ": L times se3_between's outputs";
    EXPECT_LE(reference, 16 * bound<T>) << "size " << n << ": L times the reference";
  }
}
RIGIDBATCH_COVERS(TangentWhitening, Se3MatchesUnwhitenedAndReference, "se3_between_whitened");
TEST_P(TangentWhitening, Se3MatchesUnwhitenedAndReference) {
  check_se3_whitening<float>(GetParam());
  check_se3_whitening<double>(GetParam());
}

template <class T>
void check_so3_whitening(const std::string& isa) {
  const auto poses = between_inputs<T>(large_odd_size, 82);
  const auto L = roots<T, 3>(poses.size(), 83);
  for (std::size_t n : driver_sizes<T>(isa)) {
    const auto x = prefix(poses, n);
    const auto Z = components_batch<T, 9>(x, 0), Ri = components_batch<T, 9>(x, 12), Rj = components_batch<T, 9>(x, 24);
    const auto l = prefix(L, n);
    vec3_batch<T> r(n), rw(n);
    mat3_batch<T> Ji(n), Jj(n), Jwi(n), Jwj(n);
    so3_between(Z, Ri, Rj, r, Ji, Jj);
    so3_between_whitened(Z, Ri, Rj, l, rw, Jwi, Jwj);
    ld kernel = 0, reference = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const values<9> Li = element(l, i), ji = element(Ji, i), jj = element(Jj, i), jwi = element(Jwi, i), jwj = element(Jwj, i);
      const values<3> ri = element(r, i), rwi = element(rw, i);
      worst_product<3, 1>(Li, ri.data(), rwi.data(), kernel);
      worst_product<3, 3>(Li, ji.data(), jwi.data(), kernel);
      worst_product<3, 3>(Li, jj.data(), jwj.data(), kernel);
      // Unit-scale residual and Jacobians: relative to the row sums of |L|, 8 bounds.
      const auto f = ref::so3_between(mat3_of(element(Z, i)), mat3_of(element(Ri, i)), mat3_of(element(Rj, i)));
      const M3 Lm = mat3_of(Li);
      const ref::Vec3<ld> want_r = Lm * f.r;
      const M3 want_i = Lm * f.J_i, want_j = Lm * f.J_j;
      for (int a = 0; a < 3; ++a) {
        ld e = std::fabs(rwi[a] - want_r(a));
        for (int b = 0; b < 3; ++b)
          e = std::max({e, std::fabs(jwi[3 * a + b] - want_i(a, b)), std::fabs(jwj[3 * a + b] - want_j(a, b))});
        reference = std::max(reference, std::isnan(e) ? ld(INFINITY) : e / std::max(Lm.row(a).cwiseAbs().sum(), ld(1e-300L)));
      }
    }
    log_accuracy<T>("size-" + std::to_string(n), reference);
    EXPECT_LE(kernel, bound<T>) << "size " << n << ": L times so3_between's outputs";
    EXPECT_LE(reference, 8 * bound<T>) << "size " << n << ": L times the reference";
  }
}
RIGIDBATCH_COVERS(TangentWhitening, So3MatchesUnwhitenedAndReference, "so3_between_whitened");
TEST_P(TangentWhitening, So3MatchesUnwhitenedAndReference) {
  check_so3_whitening<float>(GetParam());
  check_so3_whitening<double>(GetParam());
}

// One L for every factor gives the bits of the same L in every lane of the per-factor form, and
// L = I the unwhitened factor's bits (fma(0, x, s) = s).
template <class T>
void check_shared_and_identity() {
  const std::size_t n = 1001;
  const auto in = between_inputs<T>(n, 84);
  const auto Z = components_batch<T, 12>(in, 0), Xi = components_batch<T, 12>(in, 12), Xj = components_batch<T, 12>(in, 24);
  const auto one = roots<T, 6>(3, 85);
  T shared[36];
  for (std::size_t k = 0; k < 36; ++k) shared[k] = one(2, k);
  mat6_batch<T> L(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 36; ++k) L(i, k) = shared[k];
  twist_batch<T> r1(n), r2(n);
  mat6_batch<T> Ji1(n), Jj1(n), Ji2(n), Jj2(n);
  se3_between_whitened(Z, Xi, Xj, shared, r1, Ji1, Jj1);
  se3_between_whitened(Z, Xi, Xj, L, r2, Ji2, Jj2);
  EXPECT_EQ(differing(r1, r2) + differing(Ji1, Ji2) + differing(Jj1, Jj2), 0u) << "SE(3) shared L";
  T identity[36] = {};
  for (int k = 0; k < 6; ++k) identity[7 * k] = 1;
  se3_between_whitened(Z, Xi, Xj, identity, r1, Ji1, Jj1);
  se3_between(Z, Xi, Xj, r2, Ji2, Jj2);
  EXPECT_EQ(differing(r1, r2) + differing(Ji1, Ji2) + differing(Jj1, Jj2), 0u) << "SE(3) L = I";

  const auto Rz = components_batch<T, 9>(in, 0), Ri = components_batch<T, 9>(in, 12), Rj = components_batch<T, 9>(in, 24);
  const auto one3 = roots<T, 3>(3, 86);
  T shared3[9];
  for (std::size_t k = 0; k < 9; ++k) shared3[k] = one3(1, k);
  mat3_batch<T> L3(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 9; ++k) L3(i, k) = shared3[k];
  vec3_batch<T> s1(n), s2(n);
  mat3_batch<T> Ki1(n), Kj1(n), Ki2(n), Kj2(n);
  so3_between_whitened(Rz, Ri, Rj, shared3, s1, Ki1, Kj1);
  so3_between_whitened(Rz, Ri, Rj, L3, s2, Ki2, Kj2);
  EXPECT_EQ(differing(s1, s2) + differing(Ki1, Ki2) + differing(Kj1, Kj2), 0u) << "SO(3) shared L";
  T identity3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  so3_between_whitened(Rz, Ri, Rj, identity3, s1, Ki1, Kj1);
  so3_between(Rz, Ri, Rj, s2, Ki2, Kj2);
  EXPECT_EQ(differing(s1, s2) + differing(Ki1, Ki2) + differing(Kj1, Kj2), 0u) << "SO(3) L = I";
}
RIGIDBATCH_COVERS(TangentWhitening, SharedIsPerFactorAndIdentityIsUnwhitened, "se3_between_whitened_one",
                  "so3_between_whitened_one");
TEST_P(TangentWhitening, SharedIsPerFactorAndIdentityIsUnwhitened) {
  check_shared_and_identity<float>();
  check_shared_and_identity<double>();
}

}  // namespace
}  // namespace rigidbatch::test
