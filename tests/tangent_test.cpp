// Tangent-space calculus (rigidbatch/tangent.hpp) against the long-double reference on every ISA,
// against central finite differences of the reference's exp and log, and the identities that tie
// the Jacobians together.
#include <gtest/gtest.h>

#include "rigidbatch/error.hpp"
#include "rigidbatch/reference/tangent.hpp"
#include "rigidbatch/tangent.hpp"
#include "support/coverage.hpp"
#include "support/se3_inputs.hpp"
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

using M6 = ref::Mat6<ld>;
template <std::size_t K>
M6 mat6_of(const values<K>& v, std::size_t first = 0) {
  M6 M;
  for (int k = 0; k < 36; ++k) M(k / 6, k % 6) = v[first + k];
  return M;
}
values<36> matrix_values(const M6& M) {
  values<36> v;
  for (int k = 0; k < 36; ++k) v[k] = M(k / 6, k % 6);
  return v;
}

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

// The SO(3) blocks are unit-scale; the upper-right block rounds relative to the size of its
// entries (|rho| for Q, up to |A^{-1}|^2 |rho| ~ 7 |rho| for the inverses' -A^{-1} Q A^{-1}).
ld se3_jacobian_scale(const values<6>& x, const values<36>& want, std::size_t k) {
  if (k / 6 >= 3 || k % 6 < 3) return 1;
  ld size = std::max(ld(1), norm_of(x, 0, 3));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 3; j < 6; ++j) size = std::max(size, std::fabs(want[6 * i + j]));
  return size;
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
