// The Euler-angle kernels of all twelve axis sequences (xyz and zyx of rigidbatch/euler.hpp, the
// ten of rigidbatch/euler_sequences.hpp; to and from matrices and quaternions) against the
// long-double reference, on every ISA this CPU has; the round trips angles -> R -> angles -> R;
// and every sequence against matrices multiplied out here from elementary rotations, intrinsic
// and (through reversed_angles) extrinsic, as scipy names them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <type_traits>
#include <vector>

#include "rigidbatch/euler.hpp"
#include "rigidbatch/euler_sequences.hpp"
#include "rigidbatch/quat.hpp"
#include "support/coverage.hpp"
#include "support/op_check.hpp"
#include "support/quat_inputs.hpp"

namespace rigidbatch::test {
namespace {

namespace ref = rigidbatch::reference;
using V3 = ref::Vec3<ld>;
using M3 = ref::Mat3<ld>;

class Euler : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Euler);

// Matrix entries and quaternion components are unit-scale, angles compared relative to
// max(1, |angle|): the DESIGN.md §4 bound.
template <class T> constexpr ld bound = unit_bound<T>();

// What a sequence (a1, a2, a3) is, independently of its functions: i, j, k as in the reference.
template <int A1, int A2, int A3>
struct axes {
  static constexpr int a1 = A1, a2 = A2, a3 = A3;
  static constexpr bool proper = A1 == A3;
  static constexpr int i = A1, j = A2, k = 3 - A1 - A2;
  static constexpr int eps = (j - i + 3) % 3 == 1 ? 1 : -1;
  static M3 ref_to_rot3(const V3& e) { return ref::euler_axes_to_rot3<A1, A2, A3>(e); }
  static Q4 ref_to_quat(const V3& e) { return ref::euler_axes_to_quat<A1, A2, A3>(e); }
  static V3 ref_from_rot3(const M3& R) { return ref::rot3_to_euler_axes<A1, A2, A3>(R); }
  static V3 ref_from_quat(const Q4& q) { return ref::quat_to_euler_axes<A1, A2, A3>(q); }
  // The middle angle's range, and the lock angles at its ends (Tait-Bryan) or ends (proper).
  static constexpr ld middle_lo = proper ? 0 : -pi_ld / 2, middle_hi = proper ? pi_ld : pi_ld / 2;
  // cos(middle) (Tait-Bryan) or sin(middle) (proper): what the outer angles' condition is 1 over.
  static ld lock_distance(ld middle) { return proper ? std::sin(middle) : std::cos(middle); }
  // xyz and zyx, the sequences with entry points of their own since before the other ten, keep
  // their random inputs at the driver's largest size too (threads, streaming stores).
  static constexpr bool largest_size = (A1 == 0 && A2 == 1 && A3 == 2) || (A1 == 2 && A2 == 1 && A3 == 0);
};

// One struct per sequence with its four public functions; xyz and zyx are the existing ones.
#define EULER_SEQUENCE_FUNCTIONS(n, A1, A2, A3)                                                              \
  struct seq_##n : axes<A1, A2, A3> {                                                                       \
    static constexpr const char* name = #n;                                                                 \
    template <class A, class R> static void to_rot3(const A& a, R& r) { euler_##n##_to_rot3(a, r); }         \
    template <class R, class A> static void from_rot3(const R& r, A& a) { rot3_to_euler_##n(r, a); }         \
    template <class A, class Q> static void to_quat(const A& a, Q& q) { euler_##n##_to_quat(a, q); }         \
    template <class Q, class A> static void from_quat(const Q& q, A& a) { quat_to_euler_##n(q, a); }         \
  };
EULER_SEQUENCE_FUNCTIONS(xyz, 0, 1, 2)
EULER_SEQUENCE_FUNCTIONS(zyx, 2, 1, 0)
#define RB_EULER_SEQUENCE EULER_SEQUENCE_FUNCTIONS
#include "rigidbatch/euler_sequences.def"
#undef RB_EULER_SEQUENCE

// f(seq_...{}) for all twelve sequences.
template <class F>
void for_each_sequence(F f) {
  f(seq_xyz{});
  f(seq_zyx{});
#define RB_EULER_SEQUENCE(n, A1, A2, A3) f(seq_##n{});
#include "rigidbatch/euler_sequences.def"
#undef RB_EULER_SEQUENCE
}

// Every sequence's entry "<prefix><name><suffix>", for RIGIDBATCH_COVERS-like registration.
std::vector<std::string> entries(const std::string& prefix, const std::string& suffix) {
  std::vector<std::string> out;
  for_each_sequence([&](auto s) { out.push_back(prefix + decltype(s)::name + suffix); });
  return out;
}
#define EULER_COVERS(Test, ...) \
  static const coverage_registrar RIGIDBATCH_COVERS_CAT(covers_Euler_##Test, __LINE__)("Euler", #Test, __VA_ARGS__)

// Random sizes per sequence: every driver path below the largest size (registers, tail, several
// chunks), and for xyz and zyx the largest size too; twelve times 100003 would cost a minute.
inline const std::size_t random_size = std::min<std::size_t>(large_odd_size, 20011);
template <class S, class T>
std::vector<std::size_t> sizes(const std::string& isa) {
  if (S::largest_size) return driver_sizes<T>(isa);
  const std::size_t w = register_width<T>(isa);
  return {0, 1, w - 1, w, w + 1, 3 * w + 5, random_size};
}
template <class S>
std::size_t random_count() {
  return S::largest_size ? large_odd_size : random_size;
}

// Random angles: outer in [-pi, pi], middle over its range (or all three in [-lim, lim]).
template <class S>
std::vector<V3> random_angles(std::size_t n, std::uint64_t seed, ld lim = 0, ld margin = 0) {
  Random r(seed);
  std::vector<V3> out(n);
  for (auto& e : out)
    e = lim > 0 ? V3(r.uniform(-lim, lim), r.uniform(-lim, lim), r.uniform(-lim, lim))
                : V3(r.uniform(-pi_ld, pi_ld), r.uniform(S::middle_lo + margin, S::middle_hi - margin), r.uniform(-pi_ld, pi_ld));
  return out;
}

// Middle angle at and within 1e-9 ... 1e-3 of either lock, outer angles random; then the
// identity and outer angles of exactly +-pi.
template <class S>
std::vector<V3> edge_angles(std::uint64_t seed) {
  Random r(seed);
  std::vector<V3> out;
  for (ld d : {ld(0), 1e-9L, 1e-8L, 1e-7L, 3e-7L, 1e-6L, 1e-5L, 1e-4L, 1e-3L})
    for (ld lock : {S::middle_lo, S::middle_hi})
      for (int n = 0; n < 8; ++n) out.emplace_back(r.uniform(-pi_ld, pi_ld), lock == S::middle_lo ? lock + d : lock - d, r.uniform(-pi_ld, pi_ld));
  const ld mid = (S::middle_lo + S::middle_hi) / 2 + ld(0.25);
  out.emplace_back(0, 0, 0);
  for (ld a : {pi_ld, -pi_ld})
    for (ld c : {pi_ld, -pi_ld, ld(0), ld(1)}) {
      out.emplace_back(a, mid, c);
      out.emplace_back(c, mid, a);
    }
  return out;
}

template <class T, class Want, class Cond>
worst_case compare_angles(const vec3_batch<T>& got, Want want, Cond cond) {
  worst_case w;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const V3 b = want(i), a = vec3_of(element(got, i));
    for (int k = 0; k < 3; ++k) {
      const ld d = k == 1 ? a(k) - b(k) : angle_difference(a(k), b(k));
      const ld e = std::fabs(d) / std::max(ld(1), std::fabs(b(k))) / cond(i);
      if (!(e <= w.error)) w = {std::isnan(e) ? ld(INFINITY) : e, i, std::size_t(k), a(k), b(k)};
    }
  }
  return w;
}

// The documented ranges: outer angles in (-pi, pi] (never -pi), middle in the sequence's range.
template <class S, class T>
void expect_in_range(const vec3_batch<T>& e, const std::string& what) {
  const T pi = static_cast<T>(pi_ld);
  const T lo = static_cast<T>(S::middle_lo), hi = static_cast<T>(S::middle_hi);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const bool ok = e(i, 0) > -pi && e(i, 0) <= pi && e(i, 2) > -pi && e(i, 2) <= pi && e(i, 1) >= lo && e(i, 1) <= hi;
    if (!ok && bad++ < 3)
      ADD_FAILURE() << what << ": element " << i << " angles (" << e(i, 0) << ", " << e(i, 1) << ", " << e(i, 2)
                    << ") out of range";
  }
}

// ---- angles -> matrix, quaternion ----------------------------------------------------------

template <class S, class T>
void check_to_rot3_and_quat(const std::string& isa) {
  auto rot_kernel = [](const auto& in, auto& out) { S::to_rot3(in, out); };
  auto rot_ref = [](const values<3>& v) { return values_of(S::ref_to_rot3(vec3_of(v))); };
  auto quat_kernel = [](const auto& in, auto& out) { S::to_quat(in, out); };
  auto quat_ref = [](const values<3>& v) { return values_of(S::ref_to_quat(vec3_of(v))); };
  const std::string name = S::name;
  const auto random = to_batch<T>(random_angles<S>(random_count<S>(), 1, pi_ld));
  for (std::size_t n : sizes<S, T>(isa)) {
    expect_matches_reference<T, 9>(name + " R, size " + std::to_string(n), prefix(random, n), rot_kernel, rot_ref, unit_scale{}, bound<T>);
    expect_matches_reference<T, 4>(name + " q, size " + std::to_string(n), prefix(random, n), quat_kernel, quat_ref, unit_scale{}, bound<T>);
  }
  const auto far = concat(to_batch<T>(random_angles<S>(2000, 2, 100)), to_batch<T>(edge_angles<S>(3)));
  expect_matches_reference<T, 9>(name + " R far, near lock, edges", far, rot_kernel, rot_ref, unit_scale{}, bound<T>);
  expect_matches_reference<T, 4>(name + " q far, near lock, edges", far, quat_kernel, quat_ref, unit_scale{}, bound<T>);
  expect_nonfinite_isolated<T, 9>(prefix(random, 100), rot_kernel, rot_ref, unit_scale{}, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 4>(prefix(random, 100), quat_kernel, quat_ref, unit_scale{}, bound<T>, poison_spread::whole_output);
}
EULER_COVERS(ToRot3AndQuatMatchReference, [] {
  auto a = entries("euler_", "_to_rot3"), b = entries("euler_", "_to_quat");
  a.insert(a.end(), b.begin(), b.end());
  return a;
}());
TEST_P(Euler, ToRot3AndQuatMatchReference) {
  for_each_sequence([&](auto s) {
    check_to_rot3_and_quat<decltype(s), float>(GetParam());
    check_to_rot3_and_quat<decltype(s), double>(GetParam());
  });
}

// ---- matrix -> angles ----------------------------------------------------------------------

// Matrices exactly at lock, both locks: the entries that vanish there exactly 0, the one that
// becomes +-1 exactly that (Tait-Bryan: R_ii, R_ij, R_jk, R_kk vanish, R_ik = eps sin(middle);
// proper: R_ij, R_ik, R_ji, R_ki vanish, R_ii = cos(middle)).
template <class S, class T>
rot3_batch<T> exactly_locked_rotations(std::uint64_t seed) {
  constexpr int i = S::i, j = S::j, k = S::k;
  Random r(seed);
  std::vector<M3> Rs;
  for (ld lock : {S::middle_lo, S::middle_hi})
    for (int n = 0; n < 16; ++n) {
      M3 R = S::ref_to_rot3(V3(r.uniform(-pi_ld, pi_ld), lock, r.uniform(-pi_ld, pi_ld)));
      if constexpr (!S::proper) {
        const std::pair<int, int> zeros[4] = {{i, i}, {i, j}, {j, k}, {k, k}};
        for (const auto& [a, b] : zeros) R(a, b) = 0;
        R(i, k) = S::eps * (lock > 0 ? 1 : -1);
      } else {
        const std::pair<int, int> zeros[4] = {{i, j}, {i, k}, {j, i}, {k, i}};
        for (const auto& [a, b] : zeros) R(a, b) = 0;
        R(i, i) = lock > 0 ? -1 : 1;
      }
      Rs.push_back(R);
    }
  return to_batch<T>(Rs);
}

template <class S, class T>
void check_from_rot3(const std::string& isa) {
  std::vector<M3> Rs;
  for (const V3& e : random_angles<S>(random_count<S>(), 4)) Rs.push_back(S::ref_to_rot3(e));
  const auto random = to_batch<T>(Rs);
  std::vector<M3> edge = edge_rotations();
  for (const V3& e : edge_angles<S>(5)) edge.push_back(S::ref_to_rot3(e));
  const auto edges = concat(to_batch<T>(edge), exactly_locked_rotations<S, T>(6));

  for (const auto* in : {&random, &edges}) {
    const bool is_random = in == &random;
    for (std::size_t n : is_random ? sizes<S, T>(isa) : std::vector<std::size_t>{in->size()}) {
      const auto R = prefix(*in, n);
      vec3_batch<T> e(n);
      S::from_rot3(R, e);
      const std::string what = std::string(S::name) + (is_random ? " random, size " + std::to_string(n) : " edges");
      // Rebuilding R from the angles: well-conditioned everywhere, lock included.
      ld rebuild = 0;
      for (std::size_t i = 0; i < n; ++i)
        rebuild = std::max(rebuild, (S::ref_to_rot3(vec3_of(element(e, i))) - mat3_of(element(R, i))).cwiseAbs().maxCoeff());
      log_accuracy<T>(what + " rebuilt R", rebuild);
      EXPECT_LE(rebuild, 4 * bound<T>) << what << ": rebuilt R";
      // The angles against the reference's, the outer ones scaled by their condition number
      // max(1, 1 / lock_distance(middle)) (as in euler_test.cpp).
      const worst_case w = compare_angles(
          e, [&](std::size_t i) { return S::ref_from_rot3(mat3_of(element(R, i))); },
          [&](std::size_t i) {
            const ld d = S::lock_distance(S::ref_from_rot3(mat3_of(element(R, i)))(1));
            return std::max(ld(1), 1 / std::max(d, ld(1e-30)));
          });
      log_accuracy<T>(what + " angles from R", w.error);
      EXPECT_LE(w.error, bound<T>) << what << ": " << w.describe();
      expect_in_range<S>(e, what);
    }
  }
  // At exact lock the last angle is exactly 0, and the middle one at the lock to rounding.
  const auto locked = exactly_locked_rotations<S, T>(7);
  vec3_batch<T> e(locked.size());
  S::from_rot3(locked, e);
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_EQ(e(i, 2), T(0)) << S::name << " locked element " << i;
    EXPECT_NEAR(e(i, 1), static_cast<T>(i < e.size() / 2 ? S::middle_lo : S::middle_hi), 4 * std::numeric_limits<T>::epsilon())
        << S::name << " locked element " << i;
  }

  auto kernel = [](const auto& x, auto& out) { S::from_rot3(x, out); };
  auto reference = [](const values<9>& v) { return values_of(S::ref_from_rot3(mat3_of(v))); };
  expect_nonfinite_isolated<T, 3>(prefix(random, 100), kernel, reference, [](const values<3>&) { return ld(1e3); },
                                  bound<T>, poison_spread::whole_output);
}
EULER_COVERS(FromRot3RebuildsAndMatchesReference, entries("rot3_to_euler_", ""));
TEST_P(Euler, FromRot3RebuildsAndMatchesReference) {
  for_each_sequence([&](auto s) {
    check_from_rot3<decltype(s), float>(GetParam());
    check_from_rot3<decltype(s), double>(GetParam());
  });
}

// ---- quaternion -> angles ------------------------------------------------------------------

// Quaternions exactly at either lock, from two free components a, b: Tait-Bryan
// q_j = +-w, q_k = +-eps q_i (one of the pairs (w -+ q_j, q_i -+ eps q_k) zero); proper
// q_j = q_k = 0 (middle 0) or w = q_i = 0 (middle pi).
template <class S, class T>
quat_batch<T> exactly_locked_quats(std::uint64_t seed) {
  Random r(seed);
  quat_batch<T> q(64);
  for (std::size_t n = 0; n < q.size(); ++n) {
    const T a = T(r.uniform(-2, 2)), b = T(r.uniform(-2, 2));
    const bool hi = n >= q.size() / 2;
    T c[4] = {0, 0, 0, 0};
    if constexpr (!S::proper) {
      const T sign = hi ? 1 : -1;
      c[0] = a;
      c[1 + S::i] = b;
      c[1 + S::j] = sign * a;
      c[1 + S::k] = sign * T(S::eps) * b;
    } else if (!hi) {
      c[0] = a;
      c[1 + S::i] = b;
    } else {
      c[1 + S::j] = a;
      c[1 + S::k] = b;
    }
    for (int k = 0; k < 4; ++k) q(n, k) = c[k];
  }
  return q;
}

template <class S, class T>
void check_from_quat(const std::string& isa) {
  const auto random = to_batch<T>(random_unit_quaternions(random_count<S>(), 8));
  std::vector<Q4> edge = edge_quaternions();
  for (const Q4& q : scaled_quaternions(500, 9)) edge.push_back(q);
  for (const V3& e : edge_angles<S>(10)) {
    edge.push_back(S::ref_to_quat(e));
    edge.push_back(-S::ref_to_quat(e) * ld(7));
  }
  const auto edges = concat(to_batch<T>(edge), exactly_locked_quats<S, T>(11));

  for (const auto* in : {&random, &edges}) {
    const bool is_random = in == &random;
    for (std::size_t n : is_random ? sizes<S, T>(isa) : std::vector<std::size_t>{in->size()}) {
      const auto q = prefix(*in, n);
      vec3_batch<T> e(n);
      S::from_quat(q, e);
      const std::string what = std::string(S::name) + (is_random ? " random, size " + std::to_string(n) : " edges");
      // Direct from q every angle is accurate even next to lock: no condition factor.
      const worst_case w = compare_angles(
          e, [&](std::size_t i) { return S::ref_from_quat(quat_of(element(q, i))); }, [](std::size_t) { return ld(1); });
      log_accuracy<T>(what + " angles from q", w.error);
      EXPECT_LE(w.error, bound<T>) << what << ": " << w.describe();
      ld rebuild = 0;
      for (std::size_t i = 0; i < n; ++i)
        rebuild = std::max(rebuild, (S::ref_to_rot3(vec3_of(element(e, i))) - ref::quat_to_rot3(quat_of(element(q, i))))
                                        .cwiseAbs()
                                        .maxCoeff());
      log_accuracy<T>(what + " rebuilt R", rebuild);
      EXPECT_LE(rebuild, 4 * bound<T>) << what << ": rebuilt R";
      expect_in_range<S>(e, what);
    }
  }
  // q and -q give the same angles.
  quat_batch<T> neg(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k) neg(i, k) = -edges(i, k);
  vec3_batch<T> e1(edges.size()), e2(edges.size());
  S::from_quat(edges, e1);
  S::from_quat(neg, e2);
  const worst_case ws = compare_angles(e2, [&](std::size_t i) { return vec3_of(element(e1, i)); }, [](std::size_t) { return ld(1); });
  EXPECT_LE(ws.error, bound<T>) << S::name << " q vs -q: " << ws.describe();
  // At exact lock the last angle is exactly 0.
  const auto locked = exactly_locked_quats<S, T>(12);
  vec3_batch<T> el(locked.size());
  S::from_quat(locked, el);
  for (std::size_t i = 0; i < el.size(); ++i) EXPECT_EQ(el(i, 2), T(0)) << S::name << " locked element " << i;
  // The zero quaternion gives NaN.
  quat_batch<T> zero(3);
  vec3_batch<T> ez(3);
  S::from_quat(zero, ez);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(ez(i, k))) << S::name << " zero quaternion";

  auto kernel = [](const auto& x, auto& out) { S::from_quat(x, out); };
  auto reference = [](const values<4>& v) { return values_of(S::ref_from_quat(quat_of(v))); };
  expect_nonfinite_isolated<T, 3>(prefix(random, 100), kernel, reference, [](const values<3>&) { return ld(1e3); },
                                  bound<T>, poison_spread::whole_output);
}
EULER_COVERS(FromQuatMatchesReferenceEvenNearLock, entries("quat_to_euler_", ""));
TEST_P(Euler, FromQuatMatchesReferenceEvenNearLock) {
  for_each_sequence([&](auto s) {
    check_from_quat<decltype(s), float>(GetParam());
    check_from_quat<decltype(s), double>(GetParam());
  });
}

// ---- round trips ---------------------------------------------------------------------------

// angles -> R -> angles -> R, and angles -> q -> angles -> q, all through the kernels: the second
// rotation is the first to a few roundings everywhere (lock and +-pi included); the angles come
// back away from lock (|middle - lock| >= 0.1) to the bound times their condition number.
template <class S, class T>
void check_round_trips() {
  auto angles = random_angles<S>(20000, 13, 0, ld(0.1));
  const std::size_t well_conditioned = angles.size();
  for (const V3& e : edge_angles<S>(14)) angles.push_back(e);
  const auto e0 = to_batch<T>(angles);
  const std::size_t n = e0.size();
  rot3_batch<T> R0(n), R1(n), Rq(n);
  quat_batch<T> q0(n), q1(n);
  vec3_batch<T> e1(n), e2(n), e3(n);
  S::to_rot3(e0, R0);
  S::from_rot3(R0, e1);
  S::to_rot3(e1, R1);
  S::to_quat(e0, q0);
  S::from_quat(q0, e2);
  S::to_quat(e2, q1);
  ld dR = 0, dq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 9; ++k) dR = std::max(dR, std::fabs(ld(R1(i, k)) - ld(R0(i, k))));
    // q1 = +-q0: the angles may come back as the other triple of the same rotation.
    ld plus = 0, minus = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      plus = std::max(plus, std::fabs(ld(q1(i, k)) - ld(q0(i, k))));
      minus = std::max(minus, std::fabs(ld(q1(i, k)) + ld(q0(i, k))));
    }
    dq = std::max(dq, std::min(plus, minus));
  }
  EXPECT_LE(dR, 4 * bound<T>) << S::name << " angles -> R -> angles -> R";
  EXPECT_LE(dq, 4 * bound<T>) << S::name << " angles -> q -> angles -> q";
  auto want = [&](std::size_t i) { return vec3_of(element(e0, i)); };
  auto cond = [&](std::size_t i) { return 2 / S::lock_distance(ld(e0(i, 1))); };
  const auto head = [&](const vec3_batch<T>& b) { return prefix(b, well_conditioned); };
  const worst_case w1 = compare_angles(head(e1), want, cond);
  EXPECT_LE(w1.error, bound<T>) << S::name << " angles -> R -> angles: " << w1.describe();
  const worst_case w2 = compare_angles(head(e2), want, cond);
  EXPECT_LE(w2.error, bound<T>) << S::name << " angles -> q -> angles: " << w2.describe();
  // The two paths from q agree: quat_to_euler(q) vs rot3_to_euler(quat_to_rot3(q)).
  quat_to_rot3(q0, Rq);
  S::from_rot3(Rq, e3);
  const worst_case w3 =
      compare_angles(head(e3), [&](std::size_t i) { return vec3_of(element(e2, i)); }, cond);
  EXPECT_LE(w3.error, bound<T>) << S::name << " quaternion path vs matrix path: " << w3.describe();
}
TEST_P(Euler, RoundTrips) {
  for_each_sequence([&](auto s) {
    check_round_trips<decltype(s), float>();
    check_round_trips<decltype(s), double>();
  });
}

// ---- independent products, scipy's names ---------------------------------------------------

// Elementary rotations written out here (not the reference's Eigen::AngleAxis), and their
// products in the order scipy.spatial.transform.Rotation.from_euler defines: upper-case names
// intrinsic, R = R_a(t1) R_b(t2) R_c(t3); lower-case extrinsic, R = R_c(t3) R_b(t2) R_a(t1).
M3 elementary(int axis, ld t) {
  const ld c = std::cos(t), s = std::sin(t);
  M3 R = M3::Identity();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  R(u, u) = c;
  R(u, v) = -s;
  R(v, u) = s;
  R(v, v) = c;
  return R;
}

// Every sequence, every ISA, both types: the intrinsic name through the function itself, the
// extrinsic one through the reversed sequence and reversed_angles, for both directions.
template <class S, class T>
void check_products() {
  constexpr int a = S::a1, b = S::a2, c = S::a3;
  const std::vector<V3> angles = {{0.3L, -0.7L, 1.9L}, {-2.5L, 0.4L, -0.1L}, {1.0L, 1.2L, 3.0L}, {pi_ld, 0.5L, -pi_ld / 3}};
  const std::size_t n = angles.size();
  const auto e = to_batch<T>(angles);
  rot3_batch<T> R(n);
  S::to_rot3(e, R);
  vec3_batch<T> back(n);
  S::from_rot3(R, back);
  for (std::size_t m = 0; m < n; ++m) {
    const V3& t = angles[m];
    const M3 intrinsic = elementary(a, t(0)) * elementary(b, t(1)) * elementary(c, t(2));
    EXPECT_LE((mat3_of(element(R, m)) - intrinsic).cwiseAbs().maxCoeff(), 4 * bound<T>)
        << "intrinsic '" << char('X' + a) << char('X' + b) << char('X' + c) << "', angles " << m;
    const M3 rebuilt = elementary(a, ld(back(m, 0))) * elementary(b, ld(back(m, 1))) * elementary(c, ld(back(m, 2)));
    EXPECT_LE((rebuilt - intrinsic).cwiseAbs().maxCoeff(), 8 * bound<T>) << S::name << " angles back, " << m;
  }
}

// Extrinsic 'abc' with angles (t1, t2, t3) is rot3 of intrinsic 'cba' with (t3, t2, t1): the
// reversed sequence's functions on reversed views, written and read in place.
template <class S, class R_, class T>
void check_extrinsic() {
  static_assert(S::a1 == R_::a3 && S::a2 == R_::a2 && S::a3 == R_::a1, "R_ is S reversed");
  const std::vector<V3> angles = {{0.3L, 0.7L, 1.9L}, {-2.5L, 0.4L, -0.1L}, {1.0L, 1.2L, 3.0L}};
  const std::size_t n = angles.size();
  auto e = to_batch<T>(angles);
  rot3_batch<T> R(n);
  R_::to_rot3(reversed_angles(e), R);
  for (std::size_t m = 0; m < n; ++m) {
    const V3& t = angles[m];
    const M3 extrinsic = elementary(S::a3, t(2)) * elementary(S::a2, t(1)) * elementary(S::a1, t(0));
    EXPECT_LE((mat3_of(element(R, m)) - extrinsic).cwiseAbs().maxCoeff(), 4 * bound<T>)
        << "extrinsic '" << S::name << "' through reversed " << R_::name << ", angles " << m;
  }
  // Back to the extrinsic angles (t1, t2, t3), in place over the same planes.
  auto out = reversed_angles(e);
  R_::from_rot3(R, out);
  for (std::size_t m = 0; m < n; ++m)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(ld(e(m, k)), angles[m](k), 8 * bound<T>) << "extrinsic '" << S::name << "' angles back, " << m;
}

template <class T>
void check_all_products() {
  for_each_sequence([](auto s) { check_products<decltype(s), T>(); });
  check_extrinsic<seq_xyz, seq_zyx, T>();
  check_extrinsic<seq_zyx, seq_xyz, T>();
  check_extrinsic<seq_xzy, seq_yzx, T>();
  check_extrinsic<seq_yzx, seq_xzy, T>();
  check_extrinsic<seq_yxz, seq_zxy, T>();
  check_extrinsic<seq_zxy, seq_yxz, T>();
  check_extrinsic<seq_zxz, seq_zxz, T>();
  check_extrinsic<seq_xyx, seq_xyx, T>();
  check_extrinsic<seq_yzy, seq_yzy, T>();
}
TEST_P(Euler, MatchProductsOfElementaryRotations) {
  check_all_products<float>();
  check_all_products<double>();
}

// ---- signs, non-rotations ------------------------------------------------------------------

// Half turns about each axis with every sign of their zero entries, and their quaternions with
// signed zeros: an outer angle of magnitude pi always comes back as +pi.
template <class S, class T>
void check_outer_pi_is_positive() {
  std::vector<std::array<T, 9>> mats;
  std::vector<std::array<T, 4>> quats;
  for (int axis = 0; axis < 3; ++axis)
    for (int signs = 0; signs < 64; ++signs) {
      std::array<T, 9> R{};
      int bit = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          R[3 * i + j] = i == j ? T(i == axis ? 1 : -1) : ((signs >> bit++) & 1 ? T(-0.0) : T(0));
      mats.push_back(R);
      std::array<T, 4> q{(signs & 1) ? T(-0.0) : T(0), T(0), T(0), T(0)};
      for (int c = 0; c < 3; ++c) q[1 + c] = c == axis ? T(1) : ((signs >> (c + 1)) & 1 ? T(-0.0) : T(0));
      quats.push_back(q);
    }
  const std::size_t n = mats.size();
  rot3_batch<T> R(n);
  quat_batch<T> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 9; ++k) R(i, k) = mats[i][k];
    for (std::size_t k = 0; k < 4; ++k) q(i, k) = quats[i][k];
  }
  vec3_batch<T> eR(n), eq(n);
  S::from_rot3(R, eR);
  S::from_quat(q, eq);
  expect_in_range<S>(eR, std::string(S::name) + " half turns from R");
  expect_in_range<S>(eq, std::string(S::name) + " half turns from q");
  for (std::size_t i = 0; i < n; ++i) {
    const ld err = (S::ref_to_rot3(vec3_of(element(eR, i))) - mat3_of(element(R, i))).cwiseAbs().maxCoeff();
    EXPECT_LE(err, 4 * bound<T>) << S::name << " half turn " << i << " rebuilt";
  }
}

// Finite angles for any finite matrix; the angles of R for any positive multiple of R, including
// multiples whose squared entries would overflow or underflow; (0, 0, 0) for zero. The scaled
// copies agree to rounding of the scaled entries (unit relative error in the entries moves the
// angles by a few ulp, times their condition; the matrices are far from lock, but for the zero
// matrix, which stays exact), except the all-ones matrix (1): of rank one, its first angle is
// atan2 of two cancelled sums, as ill-conditioned as an angle can be.
template <class S, class T>
void check_non_rotations() {
  std::vector<std::array<T, 9>> mats = {
      {0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1, 1, 1}, {1, 2, 3, 4, 5, 6, 7, 8, 9},
      {2, 0, 0, 0, 0.5, 0, 0, 0, 3}, {-1, 0, 0, 0, 1, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1},
      {0.3f, -0.2f, 0.9f, 0.1f, 0.4f, -0.7f, -0.6f, 0.5f, 0.2f}};
  const std::size_t base = mats.size();
  const T scale = std::is_same_v<T, float> ? T(1e30) : T(1e300);
  for (const T f : {scale, 1 / scale})
    for (std::size_t m = 0; m < base; ++m) {
      std::array<T, 9> R = mats[m];
      for (T& x : R) x *= f;
      mats.push_back(R);
    }
  const std::size_t n = mats.size();
  rot3_batch<T> R(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 9; ++k) R(i, k) = mats[i][k];
  vec3_batch<T> e(n);
  S::from_rot3(R, e);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(e(i, k))) << S::name << " matrix " << i << " angle " << k;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(e(0, k), T(0)) << S::name << " zero matrix";
  const T tol = 64 * std::numeric_limits<T>::epsilon();
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t m = 0; m < base; ++m)
      for (std::size_t k = 0; m != 1 && k < 3; ++k)
        EXPECT_NEAR(e(base * (1 + s) + m, k), e(m, k), tol) << S::name << " matrix " << m << " scaled, angle " << k;
}
TEST_P(Euler, SignsRangesAndNonRotations) {
  for_each_sequence([](auto s) {
    check_outer_pi_is_positive<decltype(s), float>();
    check_outer_pi_is_positive<decltype(s), double>();
    check_non_rotations<decltype(s), float>();
    check_non_rotations<decltype(s), double>();
  });
}

TEST(EulerErrors, MessagesNameTheFunctionAndArgument) {
  vec3_batch<double> e(4);
  quat_batch<double> q(3);
  rot3_batch<double> R(3);
  try {
    quat_to_euler_zxz(q, e);
    FAIL() << "no exception";
  } catch (const rigidbatch::error& x) {
    EXPECT_STREQ(x.what(), "rigidbatch::quat_to_euler_zxz: 'angles' has 4 elements but 'q' has 3");
  }
  try {
    rot3_to_euler_zyx(R, e);
    FAIL() << "no exception";
  } catch (const rigidbatch::error& x) {
    EXPECT_STREQ(x.what(), "rigidbatch::rot3_to_euler_zyx: 'angles' has 4 elements but 'R' has 3");
  }
}

}  // namespace
}  // namespace rigidbatch::test
