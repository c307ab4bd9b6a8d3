// The Jacobians of acting on a point, compose, inverse, exp and log (rigidbatch/tangent.hpp), each
// fused with its value: on every ISA against the long-double reference, the values against the
// plain functions, the Jacobians against central differences of the reference, and chain rules.
#include <gtest/gtest.h>

#include "rigidbatch/error.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/so3.hpp"
#include "rigidbatch/tangent.hpp"
#include "support/coverage.hpp"
#include "support/tangent_checks.hpp"

namespace rigidbatch::test {
namespace {

class TangentJacobians : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(TangentJacobians);

template <class T> constexpr ld bound = unit_bound<T>();
using V3 = ref::Vec3<ld>;
using M3 = ref::Mat3<ld>;
using M36 = Eigen::Matrix<ld, 3, 6>;

// As in tangent_test.cpp: central differences in long double with h = 1e-6 are within 1e-11 of
// the derivative (truncation h^2 |f'''| / 6 with |f'''| = O(1) at t <= 2.5, rounding ~1e-19 / h),
// compared relative to max(1, largest entry): 1e-10 on top of the kernel's rounding.
constexpr ld fd_step = 1e-6L;
template <class T> constexpr ld fd_bound = bound<T> + 1e-10L;

template <class F>
M36 central_difference_3x6(F f, ld h) {
  M36 J;
  for (int k = 0; k < 6; ++k) J.col(k) = (f(k, h) - f(k, -h)) / (2 * h);
  return J;
}
template <std::size_t K>
M36 mat3x6_of(const values<K>& v, std::size_t first) {
  M36 M;
  for (int k = 0; k < 18; ++k) M(k / 6, k % 6) = v[first + k];
  return M;
}
template <std::size_t K>
void put_3x6(values<K>& v, std::size_t first, const M36& M) {
  for (int k = 0; k < 18; ++k) v[first + k] = M(k / 6, k % 6);
}
V3 step3(int k, ld s) {
  V3 d = V3::Zero();
  d(k) = s;
  return d;
}
Vec6 step6(int k, ld s) {
  Vec6 d = Vec6::Zero();
  d(k) = s;
  return d;
}
ld worst_relative(const Eigen::Matrix<ld, Eigen::Dynamic, Eigen::Dynamic>& got, const Eigen::Matrix<ld, Eigen::Dynamic, Eigen::Dynamic>& want) {
  return (got - want).cwiseAbs().maxCoeff() / std::max(ld(1), want.cwiseAbs().maxCoeff());
}

// Points of every size the edge poses have: 0, 1e-3, 1 and up to 1e4.
template <class T>
soa_batch<T, 3> point_inputs(std::size_t n, std::uint64_t seed) {
  auto p = random_points<T>(n, 1e4L, seed);
  const T scales[] = {0, T(1e-7), T(1e-4), 1};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) p(i, k) *= scales[i % 4];
  return p;
}
// Rotation vectors with every edge of the Jacobians (0, tiny, both sides of the series switches,
// near and at pi), then random ones with t <= pi; twists with those and |rho| up to 1e3.
template <class T>
soa_batch<T, 3> rotation_vector_inputs(std::size_t n, std::uint64_t seed) {
  const auto edges = jacobian_edge_rotation_vectors();
  if (n < 2 * edges.size()) return random_rotation_vectors<T>(n, pi_ld, seed);
  return concat(to_batch<T>(edges), random_rotation_vectors<T>(n - edges.size(), pi_ld, seed));
}


// The reference log with the sign of the kernel's where the angle is near pi (both are logs at
// pi, and within 1e-3 of it the rounding of R may pick either side).
V3 log_like(const M3& R, const V3& got) {
  const V3 want = ref::so3_log(R);
  return want.norm() > pi_ld - 1e-3L && (got + want).norm() < (got - want).norm() ? V3(-want) : want;
}
// Rotations for the logs: exp of every edge rotation vector (0, tiny, series switches, near and at
// pi) rounded to T, then random ones (some near pi); random only when n leaves no room.
template <class T>
soa_batch<T, 9> log_rotation_inputs(std::size_t n, std::uint64_t seed) {
  std::vector<M3> edges;
  for (const V3& phi : jacobian_edge_rotation_vectors()) edges.push_back(ref::so3_exp(phi));
  if (n < 2 * edges.size()) return random_rotations<T>(n, seed);
  return concat(to_batch<T>(edges), random_rotations<T>(n - edges.size(), seed));
}

// ---- acting on a point ----------------------------------------------------------------------------

template <class T>
void check_actions(const std::string& isa) {
  const std::size_t n = large_odd_size;
  const auto Rp = join(rotation_inputs<T>(n, 30), point_inputs<T>(n, 31));
  auto so3_k = [](const auto& in, auto& out) {
    so3_apply(components<9>(in, 0), components<3>(in, 9), components<3>(out, 0), components<9>(out, 3),
              components<9>(out, 12));
  };
  auto so3_r = [](const values<12>& v) {
    values<21> w;
    const M3 R = mat3_of(v);
    const V3 p = vec3_of(v, 9);
    put(w, 0, V3(R * p));
    put(w, 3, M3(ref::so3_apply_jacobian_r(R, p)));
    put(w, 12, R);
    return w;
  };
  // q and J_R are of size |p| (entries p x row of R): relative to max(1, |p|); J_p = R unit-scale.
  auto so3_scale = [](const values<12>& x, const values<21>&, std::size_t k) {
    return k < 12 ? std::max(ld(1), norm_of(x, 9, 3)) : ld(1);
  };
  expect_scaled_at_driver_sizes<T, 21>(isa, Rp, so3_k, so3_r, so3_scale, bound<T>);

  const auto gp = join(pose_inputs<T>(n, 32), point_inputs<T>(n, 33));
  auto se3_k = [](const auto& in, auto& out) {
    se3_transform_points(components<12>(in, 0), components<3>(in, 12), components<3>(out, 0),
                         components<18>(out, 3), components<9>(out, 21));
  };
  auto se3_r = [](const values<15>& v) {
    values<30> w;
    const Pose g = pose_of(v);
    const V3 p = vec3_of(v, 12);
    put(w, 0, V3(g.R * p + g.p));
    put_3x6(w, 3, M36(ref::se3_transform_jacobian_g(g, p)));
    put(w, 21, M3(g.R));
    return w;
  };
  // q relative to |p| + |t|; the rotation columns of J_g (3-5 of each row) to |p|; the rest unit.
  auto se3_scale = [](const values<15>& x, const values<30>&, std::size_t k) {
    if (k < 3) return std::max(ld(1), translations(x, {9, 12}));
    if (k < 21 && (k - 3) % 6 >= 3) return std::max(ld(1), norm_of(x, 12, 3));
    return ld(1);
  };
  expect_scaled_at_driver_sizes<T, 30>(isa, gp, se3_k, se3_r, se3_scale, bound<T>);

  // Non-finite R or p: q and J_R are products of both; J_p = R alone stays finite for a bad p.
  auto per_lane = [](const auto& v) { return relative_to_norm(v); };
  expect_nonfinite_isolated<T, 21>(prefix(Rp, 200), so3_k, so3_r, per_lane, bound<T>, poison_spread::some_output);
  expect_nonfinite_isolated<T, 30>(prefix(gp, 200), se3_k, se3_r, per_lane, bound<T>, poison_spread::some_output);
}
RIGIDBATCH_COVERS(TangentJacobians, ActionsMatchReference, "so3_apply_jacobians", "se3_transform_points_jacobians");
TEST_P(TangentJacobians, ActionsMatchReference) {
  check_actions<float>(GetParam());
  check_actions<double>(GetParam());
}

// ---- compose, inverse, exp, log -------------------------------------------------------------------

template <class T>
void check_so3_group_jacobians(const std::string& isa) {
  const std::size_t n = large_odd_size;
  const auto AB = join(rotation_inputs<T>(n, 34), rotation_inputs<T>(n, 35));
  auto compose_k = [](const auto& in, auto& out) {
    so3_compose(components<9>(in, 0), components<9>(in, 9), components<9>(out, 0), components<9>(out, 9));
  };
  auto compose_r = [](const values<18>& v) {
    values<18> w;
    put(w, 0, M3(mat3_of(v) * mat3_of(v, 9)));
    put(w, 9, M3(ref::so3_compose_jacobian_a(mat3_of(v, 9))));
    return w;
  };
  expect_matches_reference_at_driver_sizes<T, 18>(isa, AB, compose_k, compose_r, unit_scale{}, bound<T>);
  const auto R = rotation_inputs<T>(n, 36);
  auto inverse_k = [](const auto& in, auto& out) { so3_inverse(in, components<9>(out, 0), components<9>(out, 9)); };
  auto inverse_r = [](const values<9>& v) {
    values<18> w;
    put(w, 0, M3(mat3_of(v).transpose()));
    put(w, 9, M3(ref::so3_inverse_jacobian(mat3_of(v))));
    return w;
  };
  expect_matches_reference_at_driver_sizes<T, 18>(isa, R, inverse_k, inverse_r, unit_scale{}, bound<T>);
  const auto phi = rotation_vector_inputs<T>(n, 37);
  auto exp_k = [](const auto& in, auto& out) { so3_exp(in, components<9>(out, 0), components<9>(out, 9)); };
  auto exp_r = [](const values<3>& v) {
    values<18> w;
    put(w, 0, M3(ref::so3_exp(vec3_of(v))));
    put(w, 9, M3(ref::so3_right_jacobian(vec3_of(v))));
    return w;
  };
  expect_matches_reference_at_driver_sizes<T, 18>(isa, phi, exp_k, exp_r, unit_scale{}, bound<T>);
  // The log's Jacobian at the log the kernel returned (two-valued at t = pi).
  const auto Rl = log_rotation_inputs<T>(n, 39);
  auto log_k = [](const auto& in, auto& out) { so3_log(in, components<3>(out, 0), components<9>(out, 3)); };
  auto log_r = [](const values<9>& v, const values<12>& got) {
    values<12> w;
    put(w, 0, log_like(mat3_of(v), vec3_of(got)));
    put(w, 3, M3(ref::so3_right_jacobian_inv<ld>(vec3_of(got))));
    return w;
  };
  auto log_scale = [](const values<9>&, const values<12>& w, std::size_t k) {
    return k < 3 ? relative_to_norm(w, 0, 3) : ld(1);
  };
  expect_outputs_at_driver_sizes<T, 12>(isa, Rl, log_k, log_r, log_scale, bound<T>);
  const auto few = prefix(phi, 300);
  expect_nonfinite_isolated<T, 18>(few, exp_k, exp_r, unit_scale{}, bound<T>, poison_spread::whole_output);
  auto log_ref = [](const values<9>& v) {
    values<12> w;
    const V3 p = ref::so3_log(mat3_of(v));
    put(w, 0, p);
    put(w, 3, M3(ref::so3_right_jacobian_inv<ld>(p)));
    return w;
  };
  // Away from pi (the log's two values there): rotations of random vectors with t <= 3.
  const auto Rs = [&] {
    const auto v = random_rotation_vectors<T>(200, 3, 38);
    rot3_batch<T> out(200);
    so3_exp(v, out);
    return soa_batch<T, 9>(out);
  }();
  expect_nonfinite_isolated<T, 12>(Rs, log_k, log_ref, unit_scale{}, 4 * bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(TangentJacobians, So3GroupJacobiansMatchReference, "so3_compose_jacobian", "so3_inverse_jacobian",
                  "so3_exp_jacobian", "so3_log_jacobian");
TEST_P(TangentJacobians, So3GroupJacobiansMatchReference) {
  check_so3_group_jacobians<float>(GetParam());
  check_so3_group_jacobians<double>(GetParam());
}

template <class T>
void check_se3_group_jacobians(const std::string& isa) {
  const std::size_t n = large_odd_size;
  // b a rigid motion (Ad_{b^-1} = [[R^T, -R^T hat(p)], [0, R^T]] needs R^T R = I): the exp of
  // every edge twist, then random poses.
  std::vector<Pose> rigid;
  for (const Vec6& x : edge_twists()) rigid.push_back(ref::se3_exp(x));
  const auto b = n < 2 * rigid.size() ? random_poses<T>(n, 41)
                                      : concat(batch_of<T, 12>(rigid), random_poses<T>(n - rigid.size(), 41));
  const auto ab = join(pose_inputs<T>(n, 40), b);
  auto compose_k = [](const auto& in, auto& out) {
    se3_compose(components<12>(in, 0), components<12>(in, 12), components<12>(out, 0), components<36>(out, 12));
  };
  auto compose_r = [](const values<24>& v) {
    values<48> w;
    put(w, 0, ref::se3_compose(pose_of(v), pose_of(v, 12)));
    put(w, 12, M6(ref::se3_compose_jacobian_a(pose_of(v, 12))));
    return w;
  };
  // c's translation rounds relative to |p_a| + |p_b|; Ad_{b^-1}'s upper-right block is of size |p_b|.
  auto ad_scale = [](const values<48>&, std::size_t k, ld p) {
    const std::size_t e = k - 12;
    return e / 6 < 3 && e % 6 >= 3 ? std::max(ld(1), p) : ld(1);
  };
  auto compose_scale = [&](const values<24>& x, const values<48>& w, std::size_t k) {
    if (k < 12) return k < 9 ? ld(1) : std::max(ld(1), translations(x, {9, 21}));
    return ad_scale(w, k, norm_of(x, 21, 3));
  };
  expect_scaled_at_driver_sizes<T, 48>(isa, ab, compose_k, compose_r, compose_scale, bound<T>);
  const auto g = pose_inputs<T>(n, 42);
  auto inverse_k = [](const auto& in, auto& out) { se3_inverse(in, components<12>(out, 0), components<36>(out, 12)); };
  auto inverse_r = [](const values<12>& v) {
    values<48> w;
    put(w, 0, ref::se3_inverse(pose_of(v)));
    put(w, 12, M6(ref::se3_inverse_jacobian(pose_of(v))));
    return w;
  };
  auto inverse_scale = [&](const values<12>& x, const values<48>& w, std::size_t k) {
    if (k < 12) return k < 9 ? ld(1) : std::max(ld(1), norm_of(x, 9, 3));
    return ad_scale(w, k, norm_of(x, 9, 3));
  };
  expect_scaled_at_driver_sizes<T, 48>(isa, g, inverse_k, inverse_r, inverse_scale, bound<T>);
  const auto xi = join(random_points<T>(n, 1e3L, 43), rotation_vector_inputs<T>(n, 44));
  auto exp_k = [](const auto& in, auto& out) { se3_exp(in, components<12>(out, 0), components<36>(out, 12)); };
  auto exp_r = [](const values<6>& v) {
    values<48> w;
    put(w, 0, ref::se3_exp(vec6_of(v)));
    put(w, 12, M6(ref::se3_right_jacobian(vec6_of(v))));
    return w;
  };
  auto exp_scale = [](const values<6>& x, const values<48>& w, std::size_t k) {
    if (k < 12) return k < 9 ? ld(1) : std::max(ld(1), norm_of(x, 0, 3));
    return block_scale(x, &w[12], k - 12);
  };
  expect_scaled_at_driver_sizes<T, 48>(isa, xi, exp_k, exp_r, exp_scale, bound<T>);
  auto log_k = [](const auto& in, auto& out) { se3_log(in, components<6>(out, 0), components<36>(out, 6)); };
  // rho = Jl(phi)^{-1} p for the phi of the kernel's sign (se3_exp's p = Jl(phi) rho).
  auto log_r = [](const values<12>& v, const values<42>& got) {
    values<42> w;
    const Pose x = pose_of(v);
    const V3 phi_w = log_like(x.R, vec3_of(got, 3));
    put(w, 0, V3(ref::so3_left_jacobian_inv(phi_w) * x.p));
    put(w, 3, phi_w);
    put(w, 6, M6(ref::se3_right_jacobian_inv<ld>(vec6_of(got))));
    return w;
  };
  // rho rounds relative to max(1, |rho|, |p|), phi to max(1, t); the Jacobian as se3's.
  auto log_scale = [](const values<12>& x, const values<42>& w, std::size_t k) {
    if (k < 3) return std::max({ld(1), norm_of(w, 0, 3), norm_of(x, 9, 3)});
    if (k < 6) return std::max(ld(1), norm_of(w, 3, 3));
    values<6> r;
    for (std::size_t j = 0; j < 6; ++j) r[j] = w[j];
    return block_scale(r, &w[6], k - 6);
  };
  const auto gl = join(log_rotation_inputs<T>(n, 47), point_inputs<T>(n, 48));
  expect_outputs_at_driver_sizes<T, 42>(isa, gl, log_k, log_r, log_scale, bound<T>);
  auto per_lane = [](const auto& v) { return relative_to_norm(v); };
  auto small_xi = join(random_points<T>(200, 1, 45), random_rotation_vectors<T>(200, 3, 46));
  expect_nonfinite_isolated<T, 48>(small_xi, exp_k, exp_r, per_lane, 4 * bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(TangentJacobians, Se3GroupJacobiansMatchReference, "se3_compose_jacobian", "se3_inverse_jacobian",
                  "se3_exp_jacobian", "se3_log_jacobian");
TEST_P(TangentJacobians, Se3GroupJacobiansMatchReference) {
  check_se3_group_jacobians<float>(GetParam());
  check_se3_group_jacobians<double>(GetParam());
}

// The fused values are the plain functions' (the same kernels), and the exp and log Jacobians are
// so3/se3_right_jacobian(_inv) at the tangent: compared exactly.
template <class T, std::size_t K>
void expect_same(const soa_batch<T, K>& a, const soa_batch<T, K>& b, const char* what) {
  std::size_t differ = 0;
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t i = 0; i < a.size(); ++i) differ += !(a(i, k) == b(i, k));
  EXPECT_EQ(differ, 0u) << what;
}
template <class T>
void check_fused_values() {
  const std::size_t n = 3001;
  const auto R = rotation_inputs<T>(n, 50), R2 = rotation_inputs<T>(n, 51);
  const auto g = pose_inputs<T>(n, 52), g2 = pose_inputs<T>(n, 53);
  const auto p = point_inputs<T>(n, 54);
  const auto phi = rotation_vector_inputs<T>(n, 55);
  const auto xi = join(random_points<T>(n, 1e3L, 56), phi);
  vec3_batch<T> q(n), q0(n), v(n), v0(n);
  rot3_batch<T> S(n), S0(n);
  pose_batch<T> h(n), h0(n);
  twist_batch<T> x(n), x0(n);
  mat3_batch<T> J3(n), K3(n), W3(n);
  mat3x6_batch<T> J36(n);
  mat6_batch<T> J6(n), W6(n);
  so3_apply(R, p, q, J3, K3);
  so3_apply(R, p, q0);
  expect_same(q, q0, "so3_apply");
  expect_same(K3, R, "so3_apply J_p = R");
  se3_transform_points(g, p, q, J36, K3);
  se3_transform_points(g, p, q0);
  expect_same(q, q0, "se3_transform_points");
  so3_compose(R, R2, S, J3);
  so3_compose(R, R2, S0);
  expect_same(S, S0, "so3_compose");
  se3_compose(g, g2, h, J6);
  se3_compose(g, g2, h0);
  expect_same(h, h0, "se3_compose");
  so3_inverse(R, S, J3);
  so3_inverse(R, S0);
  expect_same(S, S0, "so3_inverse");
  se3_inverse(g, h, J6);
  se3_inverse(g, h0);
  expect_same(h, h0, "se3_inverse");
  so3_exp(phi, S, J3);
  so3_exp(phi, S0);
  so3_right_jacobian(phi, W3);
  expect_same(S, S0, "so3_exp");
  expect_same(J3, W3, "so3_exp J = so3_right_jacobian");
  se3_exp(xi, h, J6);
  se3_exp(xi, h0);
  se3_right_jacobian(xi, W6);
  expect_same(h, h0, "se3_exp");
  expect_same(J6, W6, "se3_exp J = se3_right_jacobian");
  so3_log(R, v, J3);
  so3_log(R, v0);
  so3_right_jacobian_inv(v0, W3);
  expect_same(v, v0, "so3_log");
  expect_same(J3, W3, "so3_log J = so3_right_jacobian_inv");
  se3_log(g, x, J6);
  se3_log(g, x0);
  se3_right_jacobian_inv(x0, W6);
  expect_same(x, x0, "se3_log");
  expect_same(J6, W6, "se3_log J = se3_right_jacobian_inv");
}
TEST_P(TangentJacobians, FusedValuesAreThePlainFunctions) {
  check_fused_values<float>();
  check_fused_values<double>();
}

// ---- against central differences of the reference ----------------------------------------------

// Right perturbations of the reference's functions, poses with |p| <= 10, points |p| <= 10, and
// tangents with t <= 2.5 (log away from its cut at pi).
template <class T>
void check_finite_differences() {
  const std::size_t n = 100;
  const auto R = random_rotations<T>(n, 60), R2 = random_rotations<T>(n, 61);
  const auto g = join(R, random_points<T>(n, 10, 62)), g2 = join(R2, random_points<T>(n, 10, 63));
  const auto p = random_points<T>(n, 10, 64);
  const auto phi = random_rotation_vectors<T>(n, 2.5L, 65);
  const auto xi = join(random_points<T>(n, 3, 66), phi);
  vec3_batch<T> q(n), v(n);
  rot3_batch<T> S(n);
  pose_batch<T> h(n);
  twist_batch<T> x(n);
  mat3_batch<T> JR(n), Jp(n), Jp_se3(n), Jc3(n), Ji3(n), Je3(n), Jl3(n);
  mat3x6_batch<T> Jg(n);
  mat6_batch<T> Jc6(n), Ji6(n), Je6(n), Jl6(n);
  so3_apply(R, p, q, JR, Jp);
  se3_transform_points(g, p, q, Jg, Jp_se3);
  so3_compose(R, R2, S, Jc3);
  se3_compose(g, g2, h, Jc6);
  so3_inverse(R, S, Ji3);
  se3_inverse(g, h, Ji6);
  so3_exp(phi, S, Je3);
  se3_exp(xi, h, Je6);
  rot3_batch<T> Rphi(n);
  pose_batch<T> gxi(n);
  so3_exp(phi, Rphi);
  se3_exp(xi, gxi);
  so3_log(Rphi, v, Jl3);
  se3_log(gxi, x, Jl6);
  enum { apply_R, apply_p, transform_g, transform_p, compose3, compose6, inverse3, inverse6, exp3, exp6, log3, log6, count };
  const char* names[count] = {"so3_apply J_R", "so3_apply J_p", "se3_transform_points J_g", "se3_transform_points J_p",
                              "so3_compose J_A", "se3_compose J_a", "so3_inverse J", "se3_inverse J", "so3_exp J",
                              "se3_exp J", "so3_log J", "se3_log J"};
  ld worst[count] = {};
  for (std::size_t i = 0; i < n; ++i) {
    const M3 r = mat3_of(element(R, i)), r2 = mat3_of(element(R2, i));
    const Pose a = pose_of(element(g, i)), b = pose_of(element(g2, i));
    const V3 pt = vec3_of(element(p, i)), ph = vec3_of(element(phi, i));
    const Vec6 t = vec6_of(element(xi, i));
    const M3 Re = ref::so3_exp(ph);
    const Pose ge = ref::se3_exp(t);
    auto act = [](const Pose& y, const V3& z) { return V3(y.R * z + y.p); };
    const ld e[count] = {
        worst_relative(mat3_of(element(JR, i)),
                       central_difference<3>([&](int k, ld s) { return V3(ref::so3_rplus<ld>(r, step3(k, s)) * pt - r * pt); }, fd_step)),
        worst_relative(mat3_of(element(Jp, i)),
                       central_difference<3>([&](int k, ld s) { return V3(r * (pt + step3(k, s)) - r * pt); }, fd_step)),
        worst_relative(mat3x6_of(element(Jg, i), 0),
                       central_difference_3x6([&](int k, ld s) { return V3(act(ref::se3_rplus(a, step6(k, s)), pt) - act(a, pt)); }, fd_step)),
        worst_relative(mat3_of(element(Jp_se3, i)),
                       central_difference<3>([&](int k, ld s) { return V3(act(a, pt + step3(k, s)) - act(a, pt)); }, fd_step)),
        worst_relative(mat3_of(element(Jc3, i)), central_difference<3>([&](int k, ld s) {
                         return ref::so3_rminus<ld>(ref::so3_rplus<ld>(r, step3(k, s)) * r2, r * r2);
                       }, fd_step)),
        worst_relative(mat6_of(element(Jc6, i)), central_difference<6>([&](int k, ld s) {
                         return ref::se3_rminus(ref::se3_compose(ref::se3_rplus(a, step6(k, s)), b), ref::se3_compose(a, b));
                       }, fd_step)),
        worst_relative(mat3_of(element(Ji3, i)), central_difference<3>([&](int k, ld s) {
                         return ref::so3_rminus<ld>(M3(ref::so3_rplus<ld>(r, step3(k, s)).transpose()), M3(r.transpose()));
                       }, fd_step)),
        worst_relative(mat6_of(element(Ji6, i)), central_difference<6>([&](int k, ld s) {
                         return ref::se3_rminus(ref::se3_inverse(ref::se3_rplus(a, step6(k, s))), ref::se3_inverse(a));
                       }, fd_step)),
        worst_relative(mat3_of(element(Je3, i)), central_difference<3>([&](int k, ld s) {
                         return ref::so3_rminus<ld>(ref::so3_exp<ld>(ph + step3(k, s)), Re);
                       }, fd_step)),
        worst_relative(mat6_of(element(Je6, i)), central_difference<6>([&](int k, ld s) {
                         return ref::se3_rminus(ref::se3_exp<ld>(t + step6(k, s)), ge);
                       }, fd_step)),
        worst_relative(mat3_of(element(Jl3, i)), central_difference<3>([&](int k, ld s) {
                         return V3(ref::so3_log<ld>(ref::so3_rplus<ld>(Re, step3(k, s))) - ref::so3_log<ld>(Re));
                       }, fd_step)),
        worst_relative(mat6_of(element(Jl6, i)), central_difference<6>([&](int k, ld s) {
                         return Vec6(ref::se3_log(ref::se3_rplus(ge, step6(k, s))) - ref::se3_log(ge));
                       }, fd_step))};
    for (int j = 0; j < count; ++j) worst[j] = std::max(worst[j], e[j]);
  }
  for (int j = 0; j < count; ++j) EXPECT_LE(worst[j], fd_bound<T>) << names[j] << " against finite differences";
}
TEST_P(TangentJacobians, MatchFiniteDifferences) {
  check_finite_differences<float>();
  check_finite_differences<double>();
}

// ---- chain rules, from the kernels' outputs (products in long double) ------------------------------

// X X^{-1} = I:  d/dX = J_A(X, X^{-1}) + J_B J_inv(X) = Ad_X - Ad_X = 0 (J_B = I).
// (a b) p = a (b p):  J_g(a b, p) J_a(a, b) = J_g(a, b p) (so3: J_R the same way).
// log(exp(tau)) = tau:  J_log(exp(tau)) J_exp(tau) = I (t <= 3).
// Each factor is within a few bounds of the reference relative to the translations it involves;
// products sum six terms of such entries: 16 bounds relative to max(1, the translations).
template <class T>
void check_chain_rules() {
  const std::size_t n = 2000;
  const auto a = join(random_rotations<T>(n, 70), random_points<T>(n, 1e3L, 71));
  const auto b = join(random_rotations<T>(n, 72), random_points<T>(n, 1e3L, 73));
  const auto p = random_points<T>(n, 1e3L, 74);
  const auto xi = join(random_points<T>(n, 1e3L, 75), tangent_inputs<T>(n, 76));
  pose_batch<T> ainv(n), ab(n), scratch(n), e(n);
  mat6_batch<T> Jinv(n), Jcomp(n), Jab_a(n), Jexp(n), Jlog(n);
  se3_inverse(a, ainv, Jinv);
  se3_compose(a, ainv, scratch, Jcomp);
  se3_compose(a, b, ab, Jab_a);
  vec3_batch<T> bp(n), q(n);
  mat3x6_batch<T> Jg_ab(n), Jg_a(n);
  mat3_batch<T> Jp(n);
  se3_transform_points(ab, p, q, Jg_ab, Jp);
  se3_transform_points(b, p, bp);
  se3_transform_points(a, bp, q, Jg_a, Jp);
  se3_exp(xi, e, Jexp);
  twist_batch<T> back(n);
  se3_log(e, back, Jlog);
  // SO(3): the rotations of the same.
  const auto Ra = components_batch<T, 9>(a, 0), Rb = components_batch<T, 9>(b, 0);
  rot3_batch<T> Rab(n), Rs(n);
  mat3_batch<T> J3ab_a(n), JR_ab(n), JR_a(n), J3exp(n), J3log(n);
  so3_compose(Ra, Rb, Rab, J3ab_a);
  so3_apply(Rab, p, q, JR_ab, Jp);
  vec3_batch<T> Rbp(n), v(n);
  so3_apply(Rb, p, Rbp);
  so3_apply(Ra, Rbp, q, JR_a, Jp);
  const auto phi = components_batch<T, 3>(xi, 3);
  so3_exp(phi, Rs, J3exp);
  so3_log(Rs, v, J3log);
  ld inverse = 0, action = 0, exp_log = 0, action3 = 0, exp_log3 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ld pa = norm_of(element(a, i), 9, 3), pb = norm_of(element(b, i), 9, 3), pp = norm_of(element(p, i), 0, 3);
    const ld rho = norm_of(element(xi, i), 0, 3);
    inverse = std::max(inverse, (mat6_of(element(Jcomp, i)) + mat6_of(element(Jinv, i))).cwiseAbs().maxCoeff() /
                                    std::max(ld(1), pa));
    const M36 lhs = mat3x6_of(element(Jg_ab, i), 0) * mat6_of(element(Jab_a, i));
    action = std::max(action, (lhs - mat3x6_of(element(Jg_a, i), 0)).cwiseAbs().maxCoeff() / std::max(ld(1), pb + pp));
    exp_log = std::max(exp_log, (mat6_of(element(Jlog, i)) * mat6_of(element(Jexp, i)) - M6::Identity()).cwiseAbs().maxCoeff() /
                                    std::max(ld(1), rho));
    const M3 lhs3 = mat3_of(element(JR_ab, i)) * mat3_of(element(J3ab_a, i));
    action3 = std::max(action3, (lhs3 - mat3_of(element(JR_a, i))).cwiseAbs().maxCoeff() / std::max(ld(1), pp));
    exp_log3 = std::max(exp_log3, (mat3_of(element(J3log, i)) * mat3_of(element(J3exp, i)) - M3::Identity()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(inverse, 16 * bound<T>) << "J_a(X, X^-1) + J_inv(X) = 0";
  EXPECT_LE(action, 16 * bound<T>) << "J_g(a b, p) J_a(a, b) = J_g(a, b p)";
  EXPECT_LE(exp_log, 16 * bound<T>) << "J_log(exp(xi)) J_exp(xi) = I";
  EXPECT_LE(action3, 16 * bound<T>) << "J_R(A B, p) J_A(A, B) = J_R(A, B p)";
  EXPECT_LE(exp_log3, 16 * bound<T>) << "J_log(exp(phi)) J_exp(phi) = I";
}
TEST_P(TangentJacobians, ChainRules) {
  check_chain_rules<float>();
  check_chain_rules<double>();
}

TEST(TangentJacobiansArguments, BadCallsNameTheArgument) {
  pose_batch<double> g(4);
  vec3_batch<double> p(4), q(4);
  mat3x6_batch<double> Jg(3);
  mat3_batch<double> Jp(4);
  try {
    se3_transform_points(g, p, q, Jg, Jp);
    ADD_FAILURE() << "no error";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("se3_transform_points"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'J_g'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rigidbatch::test
