// Translation + quaternion poses (7 planes) against the long-double reference on every ISA, and
// against the 12-plane pose kernels they stand in for.
#include <gtest/gtest.h>

#include "rigidbatch/pose_layout.hpp"
#include "rigidbatch/reference/tq.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/tq.hpp"
#include "support/batches.hpp"
#include "support/coverage.hpp"
#include "support/quat_inputs.hpp"
#include "support/se3_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Tq : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Tq);

using TQ = ref::TQ<ld>;
template <class T> constexpr ld bound = unit_bound<T>();

template <std::size_t K>
TQ tq_of(const values<K>& v, std::size_t first = 0) {
  return {vec3_of(v, first), quat_of(v, first + 3)};
}
values<7> tq_values(const TQ& g) {
  values<7> v;
  for (int k = 0; k < 3; ++k) v[k] = g.t(k);
  for (int k = 0; k < 4; ++k) v[3 + k] = g.q(k);
  return v;
}

// Random translations (1e-3..1e4, as for the 12-plane poses) and unit quaternions of both signs,
// then the edge rotations: identity, tiny angles, the axis-aligned half turns.
std::vector<TQ> tq_list(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  const auto q = random_unit_quaternions(n, seed + 1);
  std::vector<TQ> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {random_translation(r), q[i]};
  const Q4 edges[] = {{1, 0, 0, 0}, {-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1},
                      quat_of_rotvec({1e-12L, 0, 0}), quat_of_rotvec({0, 1e-7L, 2e-7L}), quat_of_rotvec({0, 0, pi_ld})};
  for (std::size_t i = 0; i < std::size(edges) && i < n; ++i) out[i].q = edges[i];
  return out;
}
template <class T>
soa_batch<T, 7> random_tq(std::size_t n, std::uint64_t seed) {
  const auto list = tq_list(n, seed);
  soa_batch<T, 7> b(n);
  for (std::size_t i = 0; i < n; ++i) set_element(b, i, tq_values(list[i]));
  return b;
}

// Quaternion components are unit-scale; translations round relative to the magnitudes summed.
auto tq_scale = [](ld translation_size) {
  return [translation_size](std::size_t k) { return k < 3 ? std::max(ld(1), translation_size) : ld(1); };
};

template <class T>
void check_products(const std::string& isa) {
  const auto ab = join(random_tq<T>(large_odd_size, 3), random_tq<T>(large_odd_size, 5));
  auto two_scale = [](const values<14>& x, const values<7>&, std::size_t k) {
    return tq_scale(norm_of(x, 0, 3) + norm_of(x, 7, 3))(k);
  };
  auto compose_k = [](const auto& in, auto& out) { tq_compose(components<7>(in, 0), components<7>(in, 7), out); };
  auto compose_r = [](const values<14>& v) { return tq_values(ref::tq_compose(tq_of(v), tq_of(v, 7))); };
  auto relative_k = [](const auto& in, auto& out) { tq_relative(components<7>(in, 0), components<7>(in, 7), out); };
  auto relative_r = [](const values<14>& v) { return tq_values(ref::tq_relative(tq_of(v), tq_of(v, 7))); };
  expect_scaled_at_driver_sizes<T, 7>(isa, ab, compose_k, compose_r, two_scale, bound<T>);
  expect_scaled_at_driver_sizes<T, 7>(isa, ab, relative_k, relative_r, two_scale, bound<T>);

  const auto g = random_tq<T>(large_odd_size, 7);
  auto inverse_k = [](const auto& in, auto& out) { tq_inverse(in, out); };
  auto inverse_r = [](const values<7>& v) { return tq_values(ref::tq_inverse(tq_of(v))); };
  auto one_scale = [](const values<7>& x, const values<7>&, std::size_t k) { return tq_scale(norm_of(x, 0, 3))(k); };
  expect_scaled_at_driver_sizes<T, 7>(isa, g, inverse_k, inverse_r, one_scale, bound<T>);

  auto per_lane = [](const auto& v) { return relative_to_norm(v); };
  expect_nonfinite_isolated<T, 7>(prefix(ab, 100), compose_k, compose_r, per_lane, bound<T>, poison_spread::some_output);
  expect_nonfinite_isolated<T, 7>(prefix(ab, 100), relative_k, relative_r, per_lane, bound<T>, poison_spread::some_output);
  expect_nonfinite_isolated<T, 7>(prefix(g, 100), inverse_k, inverse_r, per_lane, bound<T>, poison_spread::some_output);
}
RIGIDBATCH_COVERS(Tq, ProductsMatchReference, "tq_compose", "tq_relative", "tq_inverse");
TEST_P(Tq, ProductsMatchReference) {
  check_products<float>(GetParam());
  check_products<double>(GetParam());
}

template <class T>
void check_points(const std::string& isa) {
  const auto gp = join(random_tq<T>(large_odd_size, 11), random_points<T>(large_odd_size, 1e3L, 12));
  auto k = [](const auto& in, auto& out) { tq_transform_points(components<7>(in, 0), components<3>(in, 7), out); };
  auto r = [](const values<10>& v) { return values_of(ref::tq_transform_point(tq_of(v), vec3_of(v, 7))); };
  // R p + t rounds relative to |p| + |t|.
  auto scale = [](const values<10>& x, const values<3>&, std::size_t) {
    return std::max(ld(1), norm_of(x, 0, 3) + norm_of(x, 7, 3));
  };
  expect_scaled_at_driver_sizes<T, 3>(isa, gp, k, r, scale, bound<T>);
  expect_nonfinite_isolated<T, 3>(prefix(gp, 100), k, r, [](const auto& v) { return relative_to_norm(v); }, bound<T>,
                                  poison_spread::some_output);  // a NaN in t reaches its own coordinate only
}
RIGIDBATCH_COVERS(Tq, PointsMatchReference, "tq_transform_points");
TEST_P(Tq, PointsMatchReference) {
  check_points<float>(GetParam());
  check_points<double>(GetParam());
}

// ---- geodesic ------------------------------------------------------------------------------

// Inputs a (7), b (7), t: translations relative to |ta| + |tb| as in the products.
auto geodesic_scale = [](const values<15>& x, const values<7>&, std::size_t k) {
  return tq_scale(norm_of(x, 0, 3) + norm_of(x, 7, 3))(k);
};
auto geodesic_kernel = [](const auto& x, auto& out) {
  tq_interpolate(components<7>(x, 0), components<7>(x, 7), x.plane(14), out);
};
auto geodesic_ref = [](const values<15>& v) { return tq_values(ref::tq_interpolate(tq_of(v), tq_of(v, 7), v[14])); };

template <class T>
soa_batch<T, 15> geodesic_inputs(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  soa_batch<T, 1> t(n);
  const ld ts[] = {0, 1, 0.5L, 1e-7L};
  for (std::size_t i = 0; i < n; ++i) t(i, 0) = static_cast<T>(i < 4 ? ts[i] : r.uniform(-0.25L, 1.25L));
  return join(join(random_tq<T>(n, seed + 1), random_tq<T>(n, seed + 2)), t);
}

// Max over elements of |got - want| / scale for 7-plane results, q compared up to sign when
// `either_sign` (the t = 1 end point is +-qb).
template <class T>
worst_case compare_tq(const soa_batch<T, 15>& in, const tq_batch<T>& got, const soa_batch<T, 7>& want,
                      bool either_sign) {
  worst_case w;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ld dot = 0;
    for (std::size_t k = 3; k < 7; ++k) dot += ld(got(i, k)) * ld(want(i, k));
    const ld sign = either_sign && dot < 0 ? -1 : 1;
    for (std::size_t k = 0; k < 7; ++k) {
      const ld g = got(i, k), v = (k < 3 ? 1 : sign) * ld(want(i, k));
      const ld e = std::fabs(g - v) / geodesic_scale(element(in, i), {}, k);
      if (!(e <= w.error)) w = {std::isnan(e) ? ld(INFINITY) : e, i, k, g, v};
    }
  }
  return w;
}

template <class T>
void check_interpolate(const std::string& isa) {
  const auto in = geodesic_inputs<T>(large_odd_size, 31);
  // The chain relative -> log -> exp -> compose, as for se3_interpolate.
  expect_scaled_at_driver_sizes<T, 7>(isa, in, geodesic_kernel, geodesic_ref, geodesic_scale, 4 * bound<T>);
  // Isolation: op_check compares clean lanes relative to max(1, |output|), not to |ta| + |tb|;
  // translations of norm <= 1/2 make both scales 1, so the bound stays that of the accuracy check.
  soa_batch<T, 15> small = prefix(in, 100);
  for (std::size_t i = 0; i < small.size(); ++i)
    for (std::size_t first : {0u, 7u}) {
      const ld n = norm_of(element(small, i), first, 3);
      for (std::size_t k = 0; k < 3; ++k) small(i, first + k) = T(small(i, first + k) / std::max(ld(1), 2 * n));
    }
  expect_nonfinite_isolated<T, 7>(small, geodesic_kernel, geodesic_ref,
                                  [](const auto& v) { return relative_to_norm(v); }, 4 * bound<T>,
                                  poison_spread::whole_output);
  const auto a = components<7>(in, 0), b = components<7>(in, 7);
  // t = 0 gives a exactly (the step is (0, 1): qa 1 and R(qa) 0 + ta round to themselves);
  // t = 1 gives b, its q up to sign.
  tq_batch<T> c(in.size());
  tq_interpolate(a, b, T(0), c);
  for (std::size_t k = 0; k < 7; ++k)
    for (std::size_t i = 0; i < in.size(); ++i) ASSERT_EQ(c(i, k), in(i, k)) << "t = 0, element " << i << " plane " << k;
  soa_batch<T, 7> b7(in.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t k = 0; k < 7; ++k) b7(i, k) = in(i, 7 + k);
  tq_interpolate(a, b, T(1), c);
  const worst_case w = compare_tq(in, c, b7, true);
  log_accuracy<T>("interpolate t=1", w.error);
  EXPECT_LE(w.error, 4 * bound<T>) << "t = 1: " << w.describe();
  // One t for all pairs agrees with the same t given per element, bit for bit.
  soa_batch<T, 1> third(in.size());
  std::fill(third.plane(0), third.plane(0) + in.size(), T(0.375));
  tq_batch<T> c1(in.size()), c2(in.size());
  tq_interpolate(a, b, T(0.375), c1);
  tq_interpolate(a, b, third.plane(0), c2);
  for (std::size_t k = 0; k < 7; ++k)
    ASSERT_TRUE(std::equal(c1.plane(k), c1.plane(k) + in.size(), c2.plane(k))) << "plane " << k;
}
RIGIDBATCH_COVERS(Tq, InterpolateMatchesReference, "tq_interpolate", "tq_interpolate_one");
TEST_P(Tq, InterpolateMatchesReference) {
  check_interpolate<float>(GetParam());
  check_interpolate<double>(GetParam());
}

// Edge inputs: a = b, b with -q (the same rotation: the same path, bit for bit), a with -q (the
// same poses with c.q negated, bit for bit: every step is even in qa but the last product), and
// relative rotations within eps of a half turn on either side.
template <class T>
void check_interpolate_edges() {
  const std::size_t n = 257;
  const auto in = geodesic_inputs<T>(n, 41);
  const auto a = components<7>(in, 0), b = components<7>(in, 7);
  const T* t = in.plane(14);
  tq_batch<T> c(n), flipped(n);
  // a = b: a for every t.
  for (T s : {T(-0.5), T(0.3), T(2)}) {
    tq_interpolate(a, a, s, c);
    soa_batch<T, 15> aa = in;
    soa_batch<T, 7> want(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < 7; ++k) aa(i, 7 + k) = in(i, k), want(i, k) = in(i, k);
    const worst_case w = compare_tq(aa, c, want, false);
    EXPECT_LE(w.error, 4 * bound<T>) << "a = b, t = " << s << ": " << w.describe();
  }
  tq_interpolate(a, b, t, c);
  auto negated_q = [&](const soa_batch<T, 15>& x, std::size_t first) {
    soa_batch<T, 15> y = x;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 3; k < 7; ++k) y(i, first + k) = -x(i, first + k);
    return y;
  };
  const auto b_neg = negated_q(in, 7);
  tq_interpolate(components<7>(b_neg, 0), components<7>(b_neg, 7), b_neg.plane(14), flipped);
  for (std::size_t k = 0; k < 7; ++k)
    ASSERT_TRUE(std::equal(c.plane(k), c.plane(k) + n, flipped.plane(k))) << "-qb, plane " << k;
  const auto a_neg = negated_q(in, 0);
  tq_interpolate(components<7>(a_neg, 0), components<7>(a_neg, 7), a_neg.plane(14), flipped);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 7; ++k)
      ASSERT_EQ(flipped(i, k), k < 3 ? c(i, k) : -c(i, k)) << "-qa, element " << i << " plane " << k;

  // b = a (d, rotation by pi +- eps about a random axis): on the far side of pi the shorter way
  // turns the other way round. eps is far above the rounding of w = qa . qb, so the side is
  // decided by the inputs and the reference and the kernel agree.
  Random r(42);
  const ld eps = sizeof(T) == 4 ? 1e-3L : 1e-6L;
  soa_batch<T, 15> near(n);
  for (std::size_t i = 0; i < n; ++i) {
    const TQ ai = tq_of(element(in, i));
    const ld angle = pi_ld + (i % 2 ? eps : -eps) * (1 + ld(i % 5));
    const TQ rel{random_translation(r), quat_of_rotvec(r.unit_vector() * angle)};
    values<15> v;
    const auto av = tq_values(ai), bv = tq_values(ref::tq_compose(ai, rel));
    for (std::size_t k = 0; k < 7; ++k) v[k] = av[k], v[7 + k] = bv[k];
    v[14] = r.uniform(0, 1);
    set_element(near, i, v);
  }
  expect_scaled<T, 7>("near a half turn", near, geodesic_kernel, geodesic_ref, geodesic_scale, 4 * bound<T>);

  // Exactly a half turn (qa = 1, qb = (0, 0, 0, 1): w = 0 exactly): both screws are shortest; the
  // result is one of the two, and t = 1 still gives b.
  soa_batch<T, 15> half = in;
  for (std::size_t i = 0; i < n; ++i) {
    const ld q[8] = {1, 0, 0, 0, 0, 0, 0, 1};
    for (std::size_t k = 0; k < 4; ++k) half(i, 3 + k) = T(q[k]), half(i, 10 + k) = T(q[4 + k]);
  }
  tq_batch<T> h(n);
  geodesic_kernel(half, h);
  for (std::size_t i = 0; i < n; ++i) {
    const values<15> x = element(half, i);
    const TQ ai = tq_of(x), bi = tq_of(x, 7);
    const ref::Vec3<ld> d = bi.t - ai.t;
    ld best = INFINITY;
    for (ld side : {ld(1), ld(-1)}) {
      const ref::Vec3<ld> phi(0, 0, side * pi_ld);
      const ref::Vec3<ld> rho = ref::se3_log_translation(phi, d);
      const TQ step{ref::se3_exp_translation<ld>(phi * x[14], rho * x[14]), quat_of_rotvec(phi * x[14])};
      const values<7> want = tq_values(ref::tq_compose(ai, step));
      ld e = 0;
      for (std::size_t k = 0; k < 7; ++k) e = std::max(e, std::fabs(h(i, k) - want[k]) / geodesic_scale(x, want, k));
      best = std::min(best, e);
    }
    ASSERT_LE(best, 4 * bound<T>) << "half turn, element " << i << ", t = " << x[14];
  }
}
TEST_P(Tq, InterpolateEdges) {
  check_interpolate_edges<float>();
  check_interpolate_edges<double>();
}

// tq_interpolate and se3_interpolate follow the same geodesic: converted to 12 planes, the poses
// agree within the two routes' bounds (4 each) and the conversions' rounding (1 per pose: a and b
// into 12 planes for the se3 route, c for the comparison).
template <class T>
void check_interpolate_agrees_with_se3() {
  const std::size_t n = 1001;
  const auto in = geodesic_inputs<T>(n, 51);
  const auto a = components<7>(in, 0), b = components<7>(in, 7);
  tq_batch<T> c(n);
  tq_interpolate(a, b, in.plane(14), c);
  pose_batch<T> A(n), B(n), C(n), Cq(n);
  pose_from_translation_quat(components<3>(in, 0), components<4>(in, 3), A);
  pose_from_translation_quat(components<3>(in, 7), components<4>(in, 10), B);
  pose_from_translation_quat(components<3>(c, 0), components<4>(c, 3), Cq);
  se3_interpolate(A, B, in.plane(14), C);
  worst_case w;
  for (std::size_t i = 0; i < n; ++i) {
    const values<15> x = element(in, i);
    const ld size = std::max(ld(1), norm_of(x, 0, 3) + norm_of(x, 7, 3));
    for (std::size_t k = 0; k < 12; ++k) {
      const ld e = std::fabs(ld(C(i, k)) - ld(Cq(i, k))) / (k < 9 ? 1 : size);
      if (!(e <= w.error)) w = {e, i, k, ld(Cq(i, k)), ld(C(i, k))};
    }
  }
  log_accuracy<T>("against se3_interpolate", w.error);
  EXPECT_LE(w.error, 11 * bound<T>) << w.describe();
}
TEST_P(Tq, InterpolateAgreesWithTheTwelvePlaneGeodesic) {
  check_interpolate_agrees_with_se3<float>();
  check_interpolate_agrees_with_se3<double>();
}

// tq_compose is se3_compose in the other representation: converted to 12 planes, the products
// agree to the rounding of the two routes.
TEST_P(Tq, ComposeAgreesWithTheTwelvePlanePoses) {
  const std::size_t n = 1001;
  const auto a = random_tq<double>(n, 21), b = random_tq<double>(n, 22);
  tq_batch<double> c(n);
  tq_compose(a, b, c);
  pose_batch<double> A(n), B(n), C(n), Cq(n);
  auto to_pose = [](const tq_batch<double>& x, pose_batch<double>& g) {
    pose_from_translation_quat(components<3>(x, 0), components<4>(x, 3), g);
  };
  to_pose(a, A);
  to_pose(b, B);
  to_pose(c, Cq);
  se3_compose(A, B, C);
  for (std::size_t i = 0; i < n; ++i) {
    const ld size = std::max(ld(1), ld(std::hypot(a(i, 0), a(i, 1), a(i, 2)) + std::hypot(b(i, 0), b(i, 1), b(i, 2))));
    for (std::size_t k = 0; k < 12; ++k)
      ASSERT_LE(std::fabs(C(i, k) - Cq(i, k)), 4 * bound<double> * (k < 9 ? 1 : size)) << i << " " << k;
  }
}

TEST(TqArguments, BadCallsNameTheArgument) {
  tq_batch<double> a(4), b(5), c(4);
  try {
    tq_compose(a, b, c);
    ADD_FAILURE() << "no error";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("tq_compose"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'b'"), std::string::npos) << e.what();
  }
  try {
    tq_interpolate(a, a, static_cast<const double*>(nullptr), c);
    ADD_FAILURE() << "no error";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("tq_interpolate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'t'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rigidbatch::test
