// Tangent-space calculus (rigidbatch/tangent.hpp) against the long-double reference on every ISA,
// against central finite differences of the reference's exp and log, and the identities that tie
// the Jacobians together.
#include <gtest/gtest.h>

#include "rigidbatch/error.hpp"
#include "rigidbatch/reference/tangent.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/tangent.hpp"
#include "support/coverage.hpp"
#include "support/se3_inputs.hpp"
#include "support/tangent_checks.hpp"
#include "support/tangent_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Tangent : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Tangent);

template <class T> constexpr ld bound = unit_bound<T>();
using V3 = ref::Vec3<ld>;
using M3 = ref::Mat3<ld>;

// Finite differences against kernels: central differences in long double with h = 1e-6 have a
// truncation error h^2 |f'''| / 6, below 1e-11 for the functions here at t <= 3 (their third
// derivatives are O(1) away from t = 2 pi), and a rounding error ~1e-19 |f| / h ~ 1e-12: 1e-10
// covers both with a margin, on top of the kernel's own rounding.
constexpr ld fd_step = 1e-6L;
template <class T> constexpr ld fd_bound = bound<T> + 1e-10L;

// Edge rotation vectors first (every driver size sees some), then random ones with t in [0, pi].
template <class T>
soa_batch<T, 3> jacobian_inputs(std::size_t n, std::uint64_t seed) {
  const auto edges = jacobian_edge_rotation_vectors();
  return concat(to_batch<T>(edges), random_rotation_vectors<T>(n - edges.size(), pi_ld, seed));
}

// ---- SO(3) Jacobians ------------------------------------------------------------------------------

template <class F>
auto so3_jacobian_ref(F f) {
  return [f](const values<3>& v) { return values_of(M3(f(vec3_of(v)))); };
}
auto so3_jr_k = [](const auto& in, auto& out) { so3_right_jacobian(in, out); };
auto so3_jl_k = [](const auto& in, auto& out) { so3_left_jacobian(in, out); };
auto so3_jr_inv_k = [](const auto& in, auto& out) { so3_right_jacobian_inv(in, out); };
auto so3_jl_inv_k = [](const auto& in, auto& out) { so3_left_jacobian_inv(in, out); };

template <class T>
void check_so3_jacobians(const std::string& isa) {
  const auto phi = jacobian_inputs<T>(large_odd_size, 1);
  // Entries are at most ~2.6 (Jr^{-1} at t = pi): unit-scale, the DESIGN.md bound.
  const auto jr = so3_jacobian_ref([](const V3& p) { return ref::so3_right_jacobian(p); });
  const auto jl = so3_jacobian_ref([](const V3& p) { return ref::so3_left_jacobian(p); });
  const auto jr_inv = so3_jacobian_ref([](const V3& p) { return ref::so3_right_jacobian_inv(p); });
  const auto jl_inv = so3_jacobian_ref([](const V3& p) { return ref::so3_left_jacobian_inv(p); });
  expect_matches_reference_at_driver_sizes<T, 9>(isa, phi, so3_jr_k, jr, unit_scale{}, bound<T>);
  expect_matches_reference_at_driver_sizes<T, 9>(isa, phi, so3_jl_k, jl, unit_scale{}, bound<T>);
  expect_matches_reference_at_driver_sizes<T, 9>(isa, phi, so3_jr_inv_k, jr_inv, unit_scale{}, bound<T>);
  expect_matches_reference_at_driver_sizes<T, 9>(isa, phi, so3_jl_inv_k, jl_inv, unit_scale{}, bound<T>);
  const auto few = prefix(phi, 300);
  expect_nonfinite_isolated<T, 9>(few, so3_jr_k, jr, unit_scale{}, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 9>(few, so3_jl_k, jl, unit_scale{}, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 9>(few, so3_jr_inv_k, jr_inv, unit_scale{}, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 9>(few, so3_jl_inv_k, jl_inv, unit_scale{}, bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(Tangent, So3JacobiansMatchReference, "so3_right_jacobian", "so3_left_jacobian",
                  "so3_right_jacobian_inv", "so3_left_jacobian_inv");
TEST_P(Tangent, So3JacobiansMatchReference) {
  check_so3_jacobians<float>(GetParam());
  check_so3_jacobians<double>(GetParam());
}

// The defining limits, by central differences of the reference's exp and log (t <= 3, away from
// the cut of log at pi):
//   Jr:     log(exp(phi)^T exp(phi + d))        Jl:     log(exp(phi + d) exp(phi)^T)
//   Jr^-1:  log(exp(phi) exp(d)) - phi          Jl^-1:  log(exp(d) exp(phi)) - phi
template <class T>
void check_so3_finite_differences() {
  auto phi = concat(random_rotation_vectors<T>(200, 3, 2), to_batch<T>(std::vector<V3>{V3(1e-3L, 0, 0), V3(0, 0.1L, 0.1L), V3(1, 0, 0)}));
  mat3_batch<T> Jr(phi.size()), Jl(phi.size()), Jri(phi.size()), Jli(phi.size());
  so3_right_jacobian(phi, Jr);
  so3_left_jacobian(phi, Jl);
  so3_right_jacobian_inv(phi, Jri);
  so3_left_jacobian_inv(phi, Jli);
  ld worst[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < phi.size(); ++i) {
    const V3 p = vec3_of(element(phi, i));
    const M3 R = ref::so3_exp(p);
    auto step = [](int k, ld s) { V3 d = V3::Zero(); d(k) = s; return d; };
    const M3 fd[4] = {
        central_difference<3>([&](int k, ld s) { return ref::so3_log<ld>(R.transpose() * ref::so3_exp<ld>(p + step(k, s))); }, fd_step),
        central_difference<3>([&](int k, ld s) { return ref::so3_log<ld>(ref::so3_exp<ld>(p + step(k, s)) * R.transpose()); }, fd_step),
        central_difference<3>([&](int k, ld s) { return ref::so3_log<ld>(R * ref::so3_exp<ld>(step(k, s))); }, fd_step),
        central_difference<3>([&](int k, ld s) { return ref::so3_log<ld>(ref::so3_exp<ld>(step(k, s)) * R); }, fd_step)};
    const mat3_batch<T>* got[4] = {&Jr, &Jl, &Jri, &Jli};
    for (int j = 0; j < 4; ++j) worst[j] = std::max(worst[j], (mat3_of(element(*got[j], i)) - fd[j]).cwiseAbs().maxCoeff());
  }
  const char* names[4] = {"Jr", "Jl", "Jr^-1", "Jl^-1"};
  for (int j = 0; j < 4; ++j) EXPECT_LE(worst[j], fd_bound<T>) << names[j] << " against finite differences";
}
TEST_P(Tangent, So3JacobiansMatchFiniteDifferences) {
  check_so3_finite_differences<float>();
  check_so3_finite_differences<double>();
}

// Jl(phi) = Jr(-phi), and Jr Jr^{-1} = Jl Jl^{-1} = I (products in long double of the kernels'
// outputs: each factor carries the unit bound, the entries of the product are sums of three
// products of entries of size <= ~2.6, hence 8 bounds).
template <class T>
void check_so3_identities() {
  const auto phi = jacobian_inputs<T>(5000, 3);
  auto minus = phi;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < phi.size(); ++i) minus(i, k) = -phi(i, k);
  mat3_batch<T> Jr(phi.size()), Jl(phi.size()), Jr_minus(phi.size()), Jri(phi.size()), Jli(phi.size());
  so3_right_jacobian(phi, Jr);
  so3_left_jacobian(phi, Jl);
  so3_right_jacobian(minus, Jr_minus);
  so3_right_jacobian_inv(phi, Jri);
  so3_left_jacobian_inv(phi, Jli);
  ld sym = 0, right = 0, left = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    sym = std::max(sym, (mat3_of(element(Jl, i)) - mat3_of(element(Jr_minus, i))).cwiseAbs().maxCoeff());
    right = std::max(right, (mat3_of(element(Jr, i)) * mat3_of(element(Jri, i)) - M3::Identity()).cwiseAbs().maxCoeff());
    left = std::max(left, (mat3_of(element(Jl, i)) * mat3_of(element(Jli, i)) - M3::Identity()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(sym, bound<T>) << "Jl(phi) = Jr(-phi)";
  EXPECT_LE(right, 8 * bound<T>) << "Jr Jr^-1 = I";
  EXPECT_LE(left, 8 * bound<T>) << "Jl Jl^-1 = I";
}
TEST_P(Tangent, So3JacobianIdentities) {
  check_so3_identities<float>();
  check_so3_identities<double>();
}

// ---- SE(3) Jacobians ------------------------------------------------------------------------------


// Every edge rotation vector with no translation, with translations of 1e-3, 1 and 1e4 along and
// across its axis, then random twists (t in [0, pi], |rho| log-uniform in 1e-3..1e4).
template <class T>
soa_batch<T, 6> se3_jacobian_inputs(std::size_t n, std::uint64_t seed) {
  std::vector<Vec6> edges;
  for (const V3& phi : jacobian_edge_rotation_vectors()) {
    const V3 axis = phi.norm() > 0 ? V3(phi.normalized()) : V3(0, 0, 1);
    const V3 rhos[] = {V3::Zero(), axis * 1e-3L, axis.unitOrthogonal(), V3(0.3L, -0.4L, 0.866L) * 1e4L};
    for (const V3& rho : rhos) {
      Vec6 x;
      x << rho, phi;
      edges.push_back(x);
    }
  }
  return concat(batch_of<T, 6>(edges), random_twists<T>(n - edges.size(), pi_ld, seed));
}


template <class F>
auto se3_jacobian_ref(F f) {
  return [f](const values<6>& v) { return matrix_values(M6(f(vec6_of(v)))); };
}
auto se3_jr_k = [](const auto& in, auto& out) { se3_right_jacobian(in, out); };
auto se3_jl_k = [](const auto& in, auto& out) { se3_left_jacobian(in, out); };
auto se3_jr_inv_k = [](const auto& in, auto& out) { se3_right_jacobian_inv(in, out); };
auto se3_jl_inv_k = [](const auto& in, auto& out) { se3_left_jacobian_inv(in, out); };
const auto se3_jr_r = se3_jacobian_ref([](const Vec6& x) { return ref::se3_right_jacobian(x); });
const auto se3_jl_r = se3_jacobian_ref([](const Vec6& x) { return ref::se3_left_jacobian(x); });
const auto se3_jr_inv_r = se3_jacobian_ref([](const Vec6& x) { return ref::se3_right_jacobian_inv(x); });
const auto se3_jl_inv_r = se3_jacobian_ref([](const Vec6& x) { return ref::se3_left_jacobian_inv(x); });

template <class T>
void check_se3_jacobians(const std::string& isa) {
  const auto xi = se3_jacobian_inputs<T>(large_odd_size, 4);
  expect_scaled_at_driver_sizes<T, 36>(isa, xi, se3_jr_k, se3_jr_r, se3_jacobian_scale, bound<T>);
  expect_scaled_at_driver_sizes<T, 36>(isa, xi, se3_jl_k, se3_jl_r, se3_jacobian_scale, bound<T>);
  expect_scaled_at_driver_sizes<T, 36>(isa, xi, se3_jr_inv_k, se3_jr_inv_r, se3_jacobian_scale, bound<T>);
  expect_scaled_at_driver_sizes<T, 36>(isa, xi, se3_jl_inv_k, se3_jl_inv_r, se3_jacobian_scale, bound<T>);
  const auto few = prefix(xi, 200);
  auto per_lane = [](const values<36>& v) { return relative_to_norm(v); };
  expect_nonfinite_isolated<T, 36>(few, se3_jr_k, se3_jr_r, per_lane, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 36>(few, se3_jl_k, se3_jl_r, per_lane, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 36>(few, se3_jr_inv_k, se3_jr_inv_r, per_lane, bound<T>, poison_spread::whole_output);
  expect_nonfinite_isolated<T, 36>(few, se3_jl_inv_k, se3_jl_inv_r, per_lane, bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(Tangent, Se3JacobiansMatchReference, "se3_right_jacobian", "se3_left_jacobian",
                  "se3_right_jacobian_inv", "se3_left_jacobian_inv");
TEST_P(Tangent, Se3JacobiansMatchReference) {
  check_se3_jacobians<float>(GetParam());
  check_se3_jacobians<double>(GetParam());
}

// Central differences of the reference's se3_exp and se3_log, as for SO(3) (t <= 3, |rho| <= 10;
// the error of the differences scales with |rho|: compared relative to max(1, |rho|)).
template <class T>
void check_se3_finite_differences() {
  const auto rot = random_rotation_vectors<T>(200, 3, 5);
  const auto xi = join(random_points<T>(rot.size(), 10, 6), rot);
  mat6_batch<T> J[4] = {mat6_batch<T>(xi.size()), mat6_batch<T>(xi.size()), mat6_batch<T>(xi.size()),
                        mat6_batch<T>(xi.size())};
  se3_right_jacobian(xi, J[0]);
  se3_left_jacobian(xi, J[1]);
  se3_right_jacobian_inv(xi, J[2]);
  se3_left_jacobian_inv(xi, J[3]);
  ld worst[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < xi.size(); ++i) {
    const Vec6 x = vec6_of(element(xi, i));
    const Pose g = ref::se3_exp(x), ginv = ref::se3_inverse(g);
    auto step = [](int k, ld s) { Vec6 d = Vec6::Zero(); d(k) = s; return d; };
    auto log = [](const Pose& a, const Pose& b) { return ref::se3_log(ref::se3_compose(a, b)); };
    const M6 fd[4] = {
        central_difference<6>([&](int k, ld s) { return log(ginv, ref::se3_exp<ld>(x + step(k, s))); }, fd_step),
        central_difference<6>([&](int k, ld s) { return log(ref::se3_exp<ld>(x + step(k, s)), ginv); }, fd_step),
        central_difference<6>([&](int k, ld s) { return log(g, ref::se3_exp<ld>(step(k, s))); }, fd_step),
        central_difference<6>([&](int k, ld s) { return log(ref::se3_exp<ld>(step(k, s)), g); }, fd_step)};
    const ld size = std::max(ld(1), x.head<3>().norm());
    for (int j = 0; j < 4; ++j) worst[j] = std::max(worst[j], (mat6_of(element(J[j], i)) - fd[j]).cwiseAbs().maxCoeff() / size);
  }
  const char* names[4] = {"Jr", "Jl", "Jr^-1", "Jl^-1"};
  for (int j = 0; j < 4; ++j) EXPECT_LE(worst[j], fd_bound<T>) << names[j] << " against finite differences";
}
TEST_P(Tangent, Se3JacobiansMatchFiniteDifferences) {
  check_se3_finite_differences<float>();
  check_se3_finite_differences<double>();
}

// Jl(xi) = Jr(-xi), Jr Jr^{-1} = I, and Jl(xi) = Ad_{exp(xi)} Jr(xi) (Ad of the reference's exp).
// Entries of the upper-right blocks are sums of products of size up to ~7 |rho|: compared relative
// to max(1, |rho|) with 8 bounds (Ad: 16, its upper-right block adds hat(p) R Jr).
template <class T>
void check_se3_identities() {
  const auto xi = se3_jacobian_inputs<T>(5000, 7);
  auto minus = xi;
  for (std::size_t k = 0; k < 6; ++k)
    for (std::size_t i = 0; i < xi.size(); ++i) minus(i, k) = -xi(i, k);
  mat6_batch<T> Jr(xi.size()), Jl(xi.size()), Jr_minus(xi.size()), Jri(xi.size()), Jli(xi.size());
  se3_right_jacobian(xi, Jr);
  se3_left_jacobian(xi, Jl);
  se3_right_jacobian(minus, Jr_minus);
  se3_right_jacobian_inv(xi, Jri);
  se3_left_jacobian_inv(xi, Jli);
  ld sym = 0, right = 0, left = 0, adjoint = 0;
  for (std::size_t i = 0; i < xi.size(); ++i) {
    const Vec6 x = vec6_of(element(xi, i));
    const ld size = std::max(ld(1), x.head<3>().norm());
    const M6 jr = mat6_of(element(Jr, i)), jl = mat6_of(element(Jl, i));
    sym = std::max(sym, (jl - mat6_of(element(Jr_minus, i))).cwiseAbs().maxCoeff() / size);
    right = std::max(right, (jr * mat6_of(element(Jri, i)) - M6::Identity()).cwiseAbs().maxCoeff() / size);
    left = std::max(left, (jl * mat6_of(element(Jli, i)) - M6::Identity()).cwiseAbs().maxCoeff() / size);
    adjoint = std::max(adjoint, (jl - ref::se3_adjoint(ref::se3_exp(x)) * jr).cwiseAbs().maxCoeff() / size);
  }
  EXPECT_LE(sym, bound<T>) << "Jl(xi) = Jr(-xi)";
  EXPECT_LE(right, 8 * bound<T>) << "Jr Jr^-1 = I";
  EXPECT_LE(left, 8 * bound<T>) << "Jl Jl^-1 = I";
  EXPECT_LE(adjoint, 16 * bound<T>) << "Jl = Ad_exp(xi) Jr";
}
TEST_P(Tangent, Se3JacobianIdentities) {
  check_se3_identities<float>();
  check_se3_identities<double>();
}

// ---- plus and minus ---------------------------------------------------------------------------------

// X and Y = X exp(tau) for the minus tests, rounded to T.
template <class T>
soa_batch<T, 24> pose_pairs(std::size_t n, std::uint64_t seed) {
  const auto X = pose_inputs<T>(n, seed);
  const auto phi = tangent_inputs<T>(n, seed + 1);
  const auto rho = random_points<T>(n, 1e3L, seed + 2);
  soa_batch<T, 12> Y(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec6 tau;
    tau << vec3_of(element(rho, i)), vec3_of(element(phi, i));
    set_element(Y, i, values_of(ref::se3_rplus(pose_of(element(X, i)), tau)));
  }
  return join(Y, X);
}


template <class T>
void check_so3_plus_minus(const std::string& isa) {
  const std::size_t n = large_odd_size;
  const auto Xt = join(rotation_inputs<T>(n, 9), tangent_inputs<T>(n, 10));
  auto plus_k = [](const auto& in, auto& out) { so3_rplus(components<9>(in, 0), components<3>(in, 9), out); };
  auto plus_r = [](const values<12>& v) { return values_of(M3(ref::so3_rplus(mat3_of(v), vec3_of(v, 9)))); };
  expect_matches_reference_at_driver_sizes<T, 9>(isa, Xt, plus_k, plus_r, unit_scale{}, bound<T>);
  auto plus_j_k = [](const auto& in, auto& out) {
    so3_rplus(components<9>(in, 0), components<3>(in, 9), components<9>(out, 0), components<9>(out, 9),
              components<9>(out, 18));
  };
  auto plus_j_r = [](const values<12>& v) {
    values<27> w;
    const V3 tau = vec3_of(v, 9);
    put(w, 0, M3(ref::so3_rplus(mat3_of(v), tau)));
    put(w, 9, M3(ref::so3_rplus_jacobian_x(tau)));
    put(w, 18, M3(ref::so3_right_jacobian(tau)));
    return w;
  };
  expect_matches_reference_at_driver_sizes<T, 27>(isa, Xt, plus_j_k, plus_j_r, unit_scale{}, bound<T>);

  // Y (-) X with Y = X exp(tau): the tangent relative to max(1, t), as so3_log.
  const auto poses = pose_pairs<T>(n, 11);
  soa_batch<T, 18> YX = join(components_batch<T, 9>(poses, 0), components_batch<T, 9>(poses, 12));
  auto minus_k = [](const auto& in, auto& out) { so3_rminus(components<9>(in, 0), components<9>(in, 9), out); };
  auto minus_r = [](const values<18>& v) { return values_of(ref::so3_rminus(mat3_of(v), mat3_of(v, 9))); };
  expect_matches_reference_at_driver_sizes<T, 3>(isa, YX, minus_k, minus_r, [](const values<3>& v) { return relative_to_norm(v); },
                                                 bound<T>);
  auto minus_j_k = [](const auto& in, auto& out) {
    so3_rminus(components<9>(in, 0), components<9>(in, 9), components<3>(out, 0), components<9>(out, 3),
               components<9>(out, 12));
  };
  auto minus_j_r = [](const values<18>& v, const values<21>& got) {
    values<21> w;
    put(w, 0, V3(ref::so3_rminus(mat3_of(v), mat3_of(v, 9))));
    const V3 tau = vec3_of(got);
    put(w, 3, M3(ref::so3_right_jacobian_inv(tau)));
    put(w, 12, M3(-ref::so3_left_jacobian_inv(tau)));
    return w;
  };
  auto minus_scale = [](const values<18>&, const values<21>& w, std::size_t k) {
    return k < 3 ? relative_to_norm(w, 0, 3) : ld(1);
  };
  expect_outputs_at_driver_sizes<T, 21>(isa, YX, minus_j_k, minus_j_r, minus_scale, bound<T>);

  expect_nonfinite_isolated<T, 27>(prefix(Xt, 200), plus_j_k, plus_j_r, unit_scale{}, bound<T>, poison_spread::some_output);
  expect_nonfinite_isolated<T, 3>(prefix(YX, 200), minus_k, minus_r, [](const values<3>& v) { return relative_to_norm(v); },
                                  bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(Tangent, So3PlusMinusMatchReference, "so3_rplus", "so3_rplus_jacobians", "so3_rminus",
                  "so3_rminus_jacobians");
TEST_P(Tangent, So3PlusMinusMatchReference) {
  check_so3_plus_minus<float>(GetParam());
  check_so3_plus_minus<double>(GetParam());
}


template <class T>
void check_se3_plus_minus(const std::string& isa) {
  const std::size_t n = large_odd_size;
  const auto Xt = join(pose_inputs<T>(n, 12), join(random_points<T>(n, 1e3L, 13), tangent_inputs<T>(n, 14)));
  auto plus_k = [](const auto& in, auto& out) { se3_rplus(components<12>(in, 0), components<6>(in, 12), out); };
  auto plus_r = [](const values<18>& v) { return values_of(ref::se3_rplus(pose_of(v), vec6_of(v, 12))); };
  // Y = X exp(tau): R entries unit-scale; p = R_X p_E + p_X rounds relative to |p_X| + |rho|.
  auto plus_scale = [](const values<18>& x, const auto& want, std::size_t k) {
    return k < 9 ? ld(1) : pose_component_scale(want, k, translations(x, {9, 12}));
  };
  expect_scaled_at_driver_sizes<T, 12>(isa, Xt, plus_k, plus_r,
                                       [&](const values<18>& x, const values<12>& w, std::size_t k) { return plus_scale(x, w, k); },
                                       bound<T>);
  auto plus_j_k = [](const auto& in, auto& out) {
    se3_rplus(components<12>(in, 0), components<6>(in, 12), components<12>(out, 0), components<36>(out, 12),
              components<36>(out, 48));
  };
  auto plus_j_r = [](const values<18>& v) {
    values<84> w;
    const Vec6 tau = vec6_of(v, 12);
    put(w, 0, ref::se3_rplus(pose_of(v), tau));
    put(w, 12, M6(ref::se3_rplus_jacobian_x(tau)));
    put(w, 48, M6(ref::se3_right_jacobian(tau)));
    return w;
  };
  // Ad_{exp(tau)}^{-1}: its upper-right block -R^T hat(p) is of size |p| ~ |rho|.
  auto plus_j_scale = [](const values<18>& x, const values<84>& w, std::size_t k) {
    if (k < 12) return k < 9 ? ld(1) : std::max({ld(1), norm_of(w, 9, 3), translations(x, {9, 12})});
    values<6> tau;
    for (std::size_t j = 0; j < 6; ++j) tau[j] = x[12 + j];
    return k < 48 ? block_scale(tau, &w[12], k - 12) : block_scale(tau, &w[48], k - 48);
  };
  expect_scaled_at_driver_sizes<T, 84>(isa, Xt, plus_j_k, plus_j_r, plus_j_scale, bound<T>);

  const auto YX = pose_pairs<T>(n, 15);
  auto minus_k = [](const auto& in, auto& out) { se3_rminus(components<12>(in, 0), components<12>(in, 12), out); };
  auto minus_r = [](const values<24>& v) { return values_of(ref::se3_rminus(pose_of(v), pose_of(v, 12))); };
  // The log of X^{-1} Y: rho relative to max(1, |rho|, |p_X| + |p_Y|), phi to max(1, t).
  auto tangent_scale = [](const values<24>& x, const auto& w, std::size_t k) {
    return k < 3 ? std::max({ld(1), norm_of(w, 0, 3), translations(x, {9, 21})}) : std::max(ld(1), norm_of(w, 3, 3));
  };
  expect_scaled_at_driver_sizes<T, 6>(isa, YX, minus_k, minus_r,
                                      [&](const values<24>& x, const values<6>& w, std::size_t k) { return tangent_scale(x, w, k); },
                                      bound<T>);
  auto minus_j_k = [](const auto& in, auto& out) {
    se3_rminus(components<12>(in, 0), components<12>(in, 12), components<6>(out, 0), components<36>(out, 6),
               components<36>(out, 42));
  };
  auto minus_j_r = [](const values<24>& v, const values<78>& got) {
    values<78> w;
    put(w, 0, Vec6(ref::se3_rminus(pose_of(v), pose_of(v, 12))));
    const Vec6 tau = vec6_of(got);
    put(w, 6, M6(ref::se3_right_jacobian_inv(tau)));
    put(w, 42, M6(-ref::se3_left_jacobian_inv(tau)));
    return w;
  };
  auto minus_j_scale = [&](const values<24>& x, const values<78>& w, std::size_t k) {
    if (k < 6) return tangent_scale(x, w, k);
    values<6> tau;
    for (std::size_t j = 0; j < 6; ++j) tau[j] = w[j];
    return k < 42 ? block_scale(tau, &w[6], k - 6) : block_scale(tau, &w[42], k - 42);
  };
  expect_outputs_at_driver_sizes<T, 78>(isa, YX, minus_j_k, minus_j_r, minus_j_scale, bound<T>);

  auto per_lane = [](const auto& v) { return relative_to_norm(v); };
  expect_nonfinite_isolated<T, 12>(prefix(Xt, 200), plus_k, plus_r, per_lane, bound<T>, poison_spread::some_output);
  expect_nonfinite_isolated<T, 6>(prefix(YX, 200), minus_k, minus_r, per_lane, bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(Tangent, Se3PlusMinusMatchReference, "se3_rplus", "se3_rplus_jacobians", "se3_rminus",
                  "se3_rminus_jacobians");
TEST_P(Tangent, Se3PlusMinusMatchReference) {
  check_se3_plus_minus<float>(GetParam());
  check_se3_plus_minus<double>(GetParam());
}

// Jacobians of plus and minus against central differences of the reference (poses with |p| <= 10,
// t <= 2.5), relative to the largest entry of the Jacobian (the differences' error scales with it).
template <class T>
void check_plus_minus_finite_differences() {
  const std::size_t n = 100;
  const auto X = join(random_rotations<T>(n, 16), random_points<T>(n, 10, 17));
  const auto tau = join(random_points<T>(n, 3, 18), random_rotation_vectors<T>(n, 2.5L, 19));
  auto Y = X;
  for (std::size_t i = 0; i < n; ++i) set_element(Y, i, values_of(ref::se3_rplus(pose_of(element(X, i)), vec6_of(element(tau, i)))));
  pose_batch<T> out(n);
  twist_batch<T> m(n);
  mat6_batch<T> JpX(n), Jpt(n), JmY(n), JmX(n);
  se3_rplus(X, tau, out, JpX, Jpt);
  se3_rminus(Y, X, m, JmY, JmX);
  rot3_batch<T> Ro(n);
  vec3_batch<T> mo(n);
  mat3_batch<T> J3[4] = {mat3_batch<T>(n), mat3_batch<T>(n), mat3_batch<T>(n), mat3_batch<T>(n)};
  so3_rplus(components<9>(X, 0), components<3>(tau, 3), Ro, J3[0], J3[1]);
  so3_rminus(components<9>(Y, 0), components<9>(X, 0), mo, J3[2], J3[3]);
  ld worst6[4] = {0, 0, 0, 0}, worst3[4] = {0, 0, 0, 0};
  auto step6 = [](int k, ld s) { Vec6 d = Vec6::Zero(); d(k) = s; return d; };
  auto step3 = [](int k, ld s) { V3 d = V3::Zero(); d(k) = s; return d; };
  for (std::size_t i = 0; i < n; ++i) {
    const Pose x = pose_of(element(X, i)), y = pose_of(element(Y, i));
    const Vec6 t = vec6_of(element(tau, i));
    const Pose xt = ref::se3_rplus(x, t);
    const M6 fd6[4] = {
        central_difference<6>([&](int k, ld s) { return ref::se3_rminus(ref::se3_rplus(ref::se3_rplus(x, step6(k, s)), t), xt); }, fd_step),
        central_difference<6>([&](int k, ld s) { return ref::se3_rminus(ref::se3_rplus<ld>(x, t + step6(k, s)), xt); }, fd_step),
        central_difference<6>([&](int k, ld s) { return ref::se3_rminus(ref::se3_rplus(y, step6(k, s)), x); }, fd_step),
        central_difference<6>([&](int k, ld s) { return ref::se3_rminus(y, ref::se3_rplus(x, step6(k, s))); }, fd_step)};
    const mat6_batch<T>* got6[4] = {&JpX, &Jpt, &JmY, &JmX};
    for (int j = 0; j < 4; ++j)
      worst6[j] = std::max(worst6[j], (mat6_of(element(*got6[j], i)) - fd6[j]).cwiseAbs().maxCoeff() /
                                          std::max(ld(1), fd6[j].cwiseAbs().maxCoeff()));
    const M3 Rx = x.R, Ry = y.R;
    const V3 phi = t.tail<3>();
    const M3 Rxt = ref::so3_rplus(Rx, phi);
    const M3 fd3[4] = {
        central_difference<3>([&](int k, ld s) { return ref::so3_rminus<ld>(ref::so3_rplus<ld>(ref::so3_rplus<ld>(Rx, step3(k, s)), phi), Rxt); }, fd_step),
        central_difference<3>([&](int k, ld s) { return ref::so3_rminus<ld>(ref::so3_rplus<ld>(Rx, phi + step3(k, s)), Rxt); }, fd_step),
        central_difference<3>([&](int k, ld s) { return ref::so3_rminus<ld>(ref::so3_rplus<ld>(Ry, step3(k, s)), Rx); }, fd_step),
        central_difference<3>([&](int k, ld s) { return ref::so3_rminus<ld>(Ry, ref::so3_rplus<ld>(Rx, step3(k, s))); }, fd_step)};
    for (int j = 0; j < 4; ++j) worst3[j] = std::max(worst3[j], (mat3_of(element(J3[j], i)) - fd3[j]).cwiseAbs().maxCoeff());
  }
  const char* names[4] = {"plus, X", "plus, tau", "minus, Y", "minus, X"};
  for (int j = 0; j < 4; ++j) {
    EXPECT_LE(worst6[j], fd_bound<T>) << "SE(3) " << names[j];
    EXPECT_LE(worst3[j], fd_bound<T>) << "SO(3) " << names[j];
  }
}
TEST_P(Tangent, PlusMinusJacobiansMatchFiniteDifferences) {
  check_plus_minus_finite_differences<float>();
  check_plus_minus_finite_differences<double>();
}

// ---- between factors ----------------------------------------------------------------------------------


// The three poses' translations scaled down to |p| <= size.
template <class T>
soa_batch<T, 36> with_small_translations(const soa_batch<T, 36>& in, ld size) {
  auto small = in;
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t f : {9, 21, 33}) {
      const ld s = std::max(ld(1), norm_of(element(in, i), f, 3) / size);
      for (std::size_t k = 0; k < 3; ++k) small(i, f + k) = static_cast<T>(in(i, f + k) / s);
    }
  return small;
}

template <class T>
void check_between(const std::string& isa) {
  const auto in = between_inputs<T>(large_odd_size, 20);
  // The residual is the log of a pose made of three: rho relative to the translations summed.
  auto r_scale = [](const values<36>& x, const auto& w, std::size_t k) {
    return k < 3 ? std::max({ld(1), norm_of(w, 0, 3), translations(x, {9, 21, 33})}) : std::max(ld(1), norm_of(w, 3, 3));
  };
  auto res_k = [](const auto& in_, auto& out) {
    se3_between(components<12>(in_, 0), components<12>(in_, 12), components<12>(in_, 24), out);
  };
  auto res_r = [](const values<36>& v) { return values_of(ref::se3_between(pose_of(v), pose_of(v, 12), pose_of(v, 24)).r); };
  expect_scaled_at_driver_sizes<T, 6>(isa, in, res_k, res_r,
                                      [&](const values<36>& x, const values<6>& w, std::size_t k) { return r_scale(x, w, k); },
                                      bound<T>);
  auto full_k = [](const auto& in_, auto& out) {
    se3_between(components<12>(in_, 0), components<12>(in_, 12), components<12>(in_, 24), components<6>(out, 0),
                components<36>(out, 6), components<36>(out, 42));
  };
  // The Jacobians at the residual the kernel returned: J_j = Jr^{-1}(r), J_i = -J_j Ad_{Xj^{-1} Xi};
  // the upper-right block of J_i mixes translations of the size of Xi's and Xj's.
  auto full_r = [](const values<36>& v, const values<78>& got) {
    values<78> w;
    const Pose Xi = pose_of(v, 12), Xj = pose_of(v, 24);
    put(w, 0, Vec6(ref::se3_between(pose_of(v), Xi, Xj).r));
    const M6 Jj = ref::se3_right_jacobian_inv<ld>(vec6_of(got));
    put(w, 6, M6(-Jj * ref::se3_adjoint(ref::se3_compose(ref::se3_inverse(Xj), Xi))));
    put(w, 42, Jj);
    return w;
  };
  auto full_scale = [&](const values<36>& x, const values<78>& w, std::size_t k) {
    if (k < 6) return r_scale(x, w, k);
    values<6> r;
    for (std::size_t j = 0; j < 6; ++j) r[j] = w[j];
    if (k >= 42) return block_scale(r, &w[42], k - 42);
    const std::size_t e = k - 6;
    if (e / 6 >= 3 || e % 6 < 3) return ld(1);
    return std::max(block_scale(r, &w[42], e), 8 * std::max(ld(1), translations(x, {21, 33})));
  };
  expect_outputs_at_driver_sizes<T, 78>(isa, in, full_k, full_r, full_scale, bound<T>);
  // Isolation only (accuracy is checked above): op_check's helper scales each clean lane by
  // max(1, |r|) alone, while rho rounds relative to the three translations summed; with each at
  // most 1 that sum is below 3, hence 4 bounds.
  auto per_lane = [](const auto& v) { return relative_to_norm(v); };
  expect_nonfinite_isolated<T, 6>(with_small_translations(prefix(in, 200), 1), res_k, res_r, per_lane, 4 * bound<T>,
                                  poison_spread::whole_output);
}
RIGIDBATCH_COVERS(Tangent, Se3BetweenMatchesReference, "se3_between", "se3_between_residual");
TEST_P(Tangent, Se3BetweenMatchesReference) {
  check_between<float>(GetParam());
  check_between<double>(GetParam());
}

template <class T>
void check_so3_between(const std::string& isa) {
  const auto poses = between_inputs<T>(large_odd_size, 21);
  const auto in = join(join(components_batch<T, 9>(poses, 0), components_batch<T, 9>(poses, 12)),
                       components_batch<T, 9>(poses, 24));
  auto res_k = [](const auto& in_, auto& out) {
    so3_between(components<9>(in_, 0), components<9>(in_, 9), components<9>(in_, 18), out);
  };
  auto res_r = [](const values<27>& v) { return values_of(ref::so3_between(mat3_of(v), mat3_of(v, 9), mat3_of(v, 18)).r); };
  expect_matches_reference_at_driver_sizes<T, 3>(isa, in, res_k, res_r, [](const values<3>& v) { return relative_to_norm(v); },
                                                 bound<T>);
  auto full_k = [](const auto& in_, auto& out) {
    so3_between(components<9>(in_, 0), components<9>(in_, 9), components<9>(in_, 18), components<3>(out, 0),
                components<9>(out, 3), components<9>(out, 12));
  };
  auto full_r = [](const values<27>& v, const values<21>& got) {
    values<21> w;
    const M3 Ri = mat3_of(v, 9), Rj = mat3_of(v, 18);
    put(w, 0, V3(ref::so3_between(mat3_of(v), Ri, Rj).r));
    const M3 Jj = ref::so3_right_jacobian_inv<ld>(vec3_of(got));
    put(w, 3, M3(-Jj * Rj.transpose() * Ri));
    put(w, 12, Jj);
    return w;
  };
  auto full_scale = [](const values<27>&, const values<21>& w, std::size_t k) {
    return k < 3 ? relative_to_norm(w, 0, 3) : ld(1);
  };
  expect_outputs_at_driver_sizes<T, 21>(isa, in, full_k, full_r, full_scale, bound<T>);
  expect_nonfinite_isolated<T, 3>(prefix(in, 200), res_k, res_r, [](const values<3>& v) { return relative_to_norm(v); },
                                  bound<T>, poison_spread::whole_output);
}
RIGIDBATCH_COVERS(Tangent, So3BetweenMatchesReference, "so3_between", "so3_between_residual");
TEST_P(Tangent, So3BetweenMatchesReference) {
  check_so3_between<float>(GetParam());
  check_so3_between<double>(GetParam());
}

// The signs of the between Jacobians by central differences of the reference residual under right
// perturbations of Xi and Xj, and the chain rule: r = Xj (-) (Xi Z), so J_j is minus's dY and J_i
// is minus's dX times d(Xi Z)/dXi = Ad_{Z^{-1}}, all from the kernels.
template <class T>
void check_between_derivatives() {
  const std::size_t n = 100;
  const auto in = between_inputs<T>(n, 22);
  // Moderate translations for the differences.
  const auto small = with_small_translations(in, 10);
  const auto Z = components_batch<T, 12>(small, 0), Xi = components_batch<T, 12>(small, 12),
             Xj = components_batch<T, 12>(small, 24);
  twist_batch<T> r(n), m(n);
  mat6_batch<T> Ji(n), Jj(n), JmY(n), JmX(n);
  se3_between(Z, Xi, Xj, r, Ji, Jj);
  pose_batch<T> XiZ(n);
  se3_compose(Xi, Z, XiZ);
  se3_rminus(Xj, XiZ, m, JmY, JmX);
  ld fd_i = 0, fd_j = 0, chain_i = 0, chain_j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Pose z = pose_of(element(Z, i)), xi = pose_of(element(Xi, i)), xj = pose_of(element(Xj, i));
    auto res = [&](const Pose& a, const Pose& b) { return ref::se3_between(z, a, b).r; };
    auto step = [](int k, ld s) { Vec6 d = Vec6::Zero(); d(k) = s; return d; };
    const M6 di = central_difference<6>([&](int k, ld s) { return res(ref::se3_rplus(xi, step(k, s)), xj); }, fd_step);
    const M6 dj = central_difference<6>([&](int k, ld s) { return res(xi, ref::se3_rplus(xj, step(k, s))); }, fd_step);
    const M6 ji = mat6_of(element(Ji, i)), jj = mat6_of(element(Jj, i));
    fd_i = std::max(fd_i, (ji - di).cwiseAbs().maxCoeff() / std::max(ld(1), di.cwiseAbs().maxCoeff()));
    fd_j = std::max(fd_j, (jj - dj).cwiseAbs().maxCoeff() / std::max(ld(1), dj.cwiseAbs().maxCoeff()));
    // Chain rule, products in long double of kernel outputs (each within a few bounds of the
    // reference, entries summed over six products): relative to the largest entry, 16 bounds.
    const M6 chained = mat6_of(element(JmX, i)) * ref::se3_adjoint(ref::se3_inverse(z));
    chain_i = std::max(chain_i, (ji - chained).cwiseAbs().maxCoeff() / std::max(ld(1), chained.cwiseAbs().maxCoeff()));
    chain_j = std::max(chain_j, (jj - mat6_of(element(JmY, i))).cwiseAbs().maxCoeff() / std::max(ld(1), jj.cwiseAbs().maxCoeff()));
  }
  EXPECT_LE(fd_i, fd_bound<T>) << "J_i against finite differences";
  EXPECT_LE(fd_j, fd_bound<T>) << "J_j against finite differences";
  EXPECT_LE(chain_i, 16 * bound<T>) << "J_i = d(minus)/dX Ad_{Z^-1}";
  EXPECT_LE(chain_j, 16 * bound<T>) << "J_j = d(minus)/dY";
}
TEST_P(Tangent, BetweenJacobiansMatchFiniteDifferencesAndChainRule) {
  check_between_derivatives<float>();
  check_between_derivatives<double>();
}

// Xj = Xi Z exactly in the reference, rounded to T: the residual vanishes to rounding, J_j = I and
// J_i = -Ad_{Z^{-1}} to the same.
template <class T>
void check_between_at_zero() {
  const std::size_t n = 2000;
  const auto Z = random_poses<T>(n, 23), Xi = random_poses<T>(n, 24);
  pose_batch<T> Xj(n);
  for (std::size_t i = 0; i < n; ++i)
    set_element(Xj, i, values_of(ref::se3_compose(pose_of(element(Xi, i)), pose_of(element(Z, i)))));
  twist_batch<T> r(n);
  mat6_batch<T> Ji(n), Jj(n);
  se3_between(Z, Xi, Xj, r, Ji, Jj);
  ld res = 0, jj = 0, ji = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Pose z = pose_of(element(Z, i));
    // The rounding of three poses' translations moves the residual's rho by that much: relative to
    // their sum, a few roundings (4 bounds); the Jacobians' entries move with r, by <= 2 |r|.
    const ld size = std::max(ld(1), norm_of(element(Z, i), 9, 3) + norm_of(element(Xi, i), 9, 3) + norm_of(element(Xj, i), 9, 3));
    res = std::max(res, vec6_of(element(r, i)).cwiseAbs().maxCoeff() / size);
    jj = std::max(jj, (mat6_of(element(Jj, i)) - M6::Identity()).cwiseAbs().maxCoeff() / size);
    const M6 want = -ref::se3_adjoint(ref::se3_inverse(z));
    ji = std::max(ji, (mat6_of(element(Ji, i)) - want).cwiseAbs().maxCoeff() / size);
  }
  EXPECT_LE(res, 4 * bound<T>) << "residual at Xj = Xi Z";
  EXPECT_LE(jj, 4 * bound<T>) << "J_j = I at Xj = Xi Z";
  EXPECT_LE(ji, 4 * bound<T>) << "J_i = -Ad_{Z^-1} at Xj = Xi Z";
}
TEST_P(Tangent, BetweenVanishesAtTheMeasurement) {
  check_between_at_zero<float>();
  check_between_at_zero<double>();
}

TEST(TangentArguments, BadCallsNameTheArgument) {
  vec3_batch<double> phi(4);
  mat3_batch<double> J(5);
  try {
    so3_right_jacobian(phi, J);
    ADD_FAILURE() << "no error";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("so3_right_jacobian"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'J'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rigidbatch::test
