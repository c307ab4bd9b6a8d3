// Product-of-exponentials chains: forward kinematics, both Jacobians and the joint frames against
// the long-double reference on every ISA, for every chain length 1..16; the Jacobians against central finite
// differences of the reference's forward kinematics and against each other through Ad_g; the
// joint frames against forward kinematics (whole and truncated chains); the notes' two-link example; a published six-joint arm; and the chain object's checks.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "rigidbatch/chain.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/operations.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/reference/chain.hpp"
#include "support/coverage.hpp"
#include "support/screw_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Chains : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Chains);

using RefChain = ref::Chain<ld>;

// A chain of n joints: revolute, revolute, prismatic, screw, ... with random unit axes through
// points up to 1 from the origin, pitches in [-0.5, 0.5], a random home pose with |p| <= 1.
struct test_chain {
  chain object;
  RefChain reference;
};
test_chain random_chain(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  std::vector<joint> joints;
  RefChain rc;
  for (std::size_t i = 0; i < n; ++i) {
    const V3 w = r.unit_vector(), q = r.unit_vector() * r.uniform(0, 1);
    const std::array<double, 3> wd{double(w(0)), double(w(1)), double(w(2))}, qd{double(q(0)), double(q(1)), double(q(2))};
    joint j = i % 4 == 2 ? prismatic_joint(wd) : i % 4 == 3 ? screw_joint(wd, qd, double(r.uniform(-0.5L, 0.5L)))
                                                          : revolute_joint(wd, qd);
    joints.push_back(j);
    Vec6 xi;
    for (int k = 0; k < 6; ++k) xi(k) = j.twist[k];
    rc.twists.push_back(xi);
  }
  const Pose home{ref::so3_exp(r.rotation_vector(pi_ld)), r.unit_vector() * r.uniform(0, 1)};
  std::array<double, 12> h;
  for (int k = 0; k < 9; ++k) h[k] = double(home.R(k / 3, k % 3));
  for (int k = 0; k < 3; ++k) h[9 + k] = double(home.p(k));
  // The reference uses the same (double) values the chain holds.
  for (int k = 0; k < 9; ++k) rc.home.R(k / 3, k % 3) = h[k];
  for (int k = 0; k < 3; ++k) rc.home.p(k) = h[9 + k];
  return {chain(joints, h), rc};
}

// Joint values uniform in [-pi, pi], and rows of 0, pi and -pi for every joint.
template <class T, std::size_t n>
soa_batch<T, n> random_joint_values(std::size_t count, std::uint64_t seed) {
  Random r(seed);
  soa_batch<T, n> th(count);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const ld edges[] = {0, pi_ld, -pi_ld};
      th(i, k) = static_cast<T>(i < 3 ? edges[i] : i == 3 && k % 2 ? pi_ld : r.uniform(-pi_ld, pi_ld));
    }
  return th;
}

template <class T, std::size_t n>
std::vector<ld> theta_at(const soa_batch<T, n>& th, std::size_t i) {
  std::vector<ld> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = th(i, k);
  return t;
}

// The size a chain's translations round relative to: |p(0)| plus each joint's |v| (|q| for a
// revolute joint), at least 1.
ld reach(const RefChain& c) {
  ld s = c.home.p.norm();
  for (const Vec6& xi : c.twists) s += xi.head<3>().norm();
  return std::max(ld(1), s);
}

// Each joint adds its exponential's rounding (a few ulp) and one product's; the n factors'
// errors add up, so the bounds grow with n: unit_bound (DESIGN.md §4) per joint.
template <class T>
ld chain_bound(std::size_t n) {
  return unit_bound<T>() * ld(n);
}

template <class T, std::size_t n>
std::vector<std::size_t> sizes_for(const std::string& isa) {
  const std::size_t w = register_width<T>(isa);
  if (n == 6) return {0, 1, w - 1, w, w + 1, 3 * w + 5, large_odd_size};
  return {1, w + 1, 3 * w + 5};
}

template <class T, std::size_t n>
void check_fk(const std::string& isa) {
  const test_chain c = random_chain(n, 100 + n);
  const auto th = random_joint_values<T, n>(large_odd_size, 200 + n);
  const ld scale_p = reach(c.reference);
  for (std::size_t size : sizes_for<T, n>(isa)) {
    const auto x = prefix(th, size);
    pose_batch<T> g(size);
    chain_forward_kinematics(c.object, x, g);
    worst_case w;
    for (std::size_t i = 0; i < size; ++i) {
      const values<12> want = values_of(ref::chain_forward_kinematics(c.reference, theta_at(x, i)));
      for (std::size_t k = 0; k < 12; ++k) {
        const ld e = std::fabs(g(i, k) - want[k]) / (k < 9 ? ld(1) : scale_p);
        if (!(e <= w.error)) w = {std::isnan(e) ? inf_ld : e, i, k, ld(g(i, k)), want[k]};
      }
    }
    if (size > 1000) log_accuracy<T>("chain_fk_" + std::to_string(n), w.error);
    EXPECT_LE(w.error, chain_bound<T>(n)) << n << " joints, size " << size << ": " << w.describe();
  }
  auto kernel = [&](const auto& in, auto& out) { chain_forward_kinematics(c.object, in, out); };
  expect_poison_stays_in_lane<T, 12>(prefix(th, 64), kernel);
}

template <class T, std::size_t n>
void check_jacobians(const std::string& isa) {
  const test_chain c = random_chain(n, 300 + n);
  const auto th = random_joint_values<T, n>(n == 6 ? 20000 : 200, 400 + n);
  const ld scale_v = reach(c.reference);
  for (bool body : {false, true}) {
    for (std::size_t size : sizes_for<T, n>(isa)) {
      if (size > th.size()) continue;
      const auto x = prefix(th, size);
      soa_batch<T, 6 * n> J(size);
      if (body) chain_body_jacobian(c.object, x, J);
      else chain_spatial_jacobian(c.object, x, J);
      worst_case w;
      for (std::size_t i = 0; i < size; ++i) {
        const auto want = body ? ref::chain_body_jacobian(c.reference, theta_at(x, i))
                               : ref::chain_spatial_jacobian(c.reference, theta_at(x, i));
        for (std::size_t k = 0; k < 6 * n; ++k) {
          const ld wk = want(k % 6, k / 6);
          const ld e = std::fabs(J(i, k) - wk) / (k % 6 < 3 ? scale_v : ld(1));
          if (!(e <= w.error)) w = {std::isnan(e) ? inf_ld : e, i, k, ld(J(i, k)), wk};
        }
      }
      if (size == 3 * register_width<T>(isa) + 5)
        log_accuracy<T>(std::string(body ? "chain_body_jacobian_" : "chain_spatial_jacobian_") + std::to_string(n), w.error);
      // The body Jacobian is the spatial one moved by Ad_g^-1 (one more rounding relative to the reach).
      EXPECT_LE(w.error, (body ? 2 : 1) * chain_bound<T>(n))
          << (body ? "body" : "spatial") << ", " << n << " joints, size " << size << ": " << w.describe();
    }
  }
  auto spatial = [&](const auto& in, auto& out) { chain_spatial_jacobian(c.object, in, out); };
  auto body = [&](const auto& in, auto& out) { chain_body_jacobian(c.object, in, out); };
  // The spatial Jacobian does not depend on the last joint (column i sees joints before i).
  expect_poison_stays_in_lane<T, 6 * n>(prefix(th, 64), spatial, {}, {n - 1});
  expect_poison_stays_in_lane<T, 6 * n>(prefix(th, 64), body);
}

// Frame j is the product of the first j + 1 joint exponentials: j + 1 factors' errors.
template <class T, std::size_t n>
void check_frames(const std::string& isa) {
  const test_chain c = random_chain(n, 1100 + n);
  const auto th = random_joint_values<T, n>(n == 16 ? 3000 : 200, 1200 + n);
  const ld scale_p = reach(c.reference);
  for (std::size_t size : sizes_for<T, n>(isa)) {
    if (size > th.size()) continue;
    const auto x = prefix(th, size);
    soa_batch<T, 12 * n> P(size);
    chain_joint_frames(c.object, x, P);
    // Frame j against its own bound chain_bound(j + 1); the largest error over all frames is logged.
    worst_case w;
    ld largest = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const std::vector<Pose> want = ref::chain_joint_frames(c.reference, theta_at(x, i));
      for (std::size_t j = 0; j < n; ++j) {
        const values<12> wj = values_of(want[j]);
        for (std::size_t k = 0; k < 12; ++k) {
          const ld e = std::fabs(P(i, 12 * j + k) - wj[k]) / (k < 9 ? ld(1) : scale_p);
          largest = std::isnan(e) ? inf_ld : std::max(largest, e);
          const ld r = e / chain_bound<T>(j + 1);
          if (!(r <= w.error)) w = {std::isnan(r) ? inf_ld : r, i, 12 * j + k, ld(P(i, 12 * j + k)), wj[k]};
        }
      }
    }
    if (size == 3 * register_width<T>(isa) + 5) log_accuracy<T>("chain_frames_" + std::to_string(n), largest);
    EXPECT_LE(w.error, 1) << n << " joints, size " << size << ", error / bound: " << w.describe();
  }
  auto kernel = [&](const auto& in, auto& out) { chain_joint_frames(c.object, in, out); };
  expect_poison_stays_in_lane<T, 12 * n>(prefix(th, 64), kernel);
}

template <class T, std::size_t... n>
void for_every_length(const std::string& isa, std::index_sequence<n...>, int which) {
  if (which == 0) (check_fk<T, n + 1>(isa), ...);
  else if (which == 1) (check_jacobians<T, n + 1>(isa), ...);
  else (check_frames<T, n + 1>(isa), ...);
}

#define RB_CHAIN_LIST(prefix)                                                                                  \
  prefix "1", prefix "2", prefix "3", prefix "4", prefix "5", prefix "6", prefix "7", prefix "8", prefix "9", \
      prefix "10", prefix "11", prefix "12", prefix "13", prefix "14", prefix "15", prefix "16"
RIGIDBATCH_COVERS(Chains, ForwardKinematicsMatchesReference, RB_CHAIN_LIST("chain_fk_"));
TEST_P(Chains, ForwardKinematicsMatchesReference) {
  for_every_length<float>(GetParam(), std::make_index_sequence<16>(), 0);
  for_every_length<double>(GetParam(), std::make_index_sequence<16>(), 0);
}
RIGIDBATCH_COVERS(Chains, JacobiansMatchReference, RB_CHAIN_LIST("chain_spatial_jacobian_"),
                  RB_CHAIN_LIST("chain_body_jacobian_"));
TEST_P(Chains, JacobiansMatchReference) {
  for_every_length<float>(GetParam(), std::make_index_sequence<16>(), 1);
  for_every_length<double>(GetParam(), std::make_index_sequence<16>(), 1);
}

RIGIDBATCH_COVERS(Chains, JointFramesMatchReference, RB_CHAIN_LIST("chain_frames_"));
TEST_P(Chains, JointFramesMatchReference) {
  for_every_length<float>(GetParam(), std::make_index_sequence<16>(), 2);
  for_every_length<double>(GetParam(), std::make_index_sequence<16>(), 2);
}

// ---- properties ---------------------------------------------------------------------------------

// The last frame composed with g(0) is forward kinematics, and frame j is the forward kinematics of
// the chain's first j + 1 joints with home I, both exactly: the frames are forward kinematics'
// running product, and composing with I multiplies by 1 and adds 0 (the values compare equal; a
// zero's sign may differ). theta = 0 gives identity frames exactly.
template <class T, std::size_t n>
void check_frames_are_forward_kinematics() {
  const test_chain c = random_chain(n, 1300 + n);
  const auto th = random_joint_values<T, n>(500, 1400 + n);
  soa_batch<T, 12 * n> P(th.size());
  chain_joint_frames(c.object, th, P);
  pose_batch<T> g(th.size()), last(th.size()), home(th.size()), composed(th.size());
  chain_forward_kinematics(c.object, th, g);
  for (std::size_t i = 0; i < th.size(); ++i)
    for (std::size_t k = 0; k < 12; ++k) last(i, k) = P(i, 12 * (n - 1) + k), home(i, k) = T(c.object.home()[k]);
  se3_compose(last, home, composed);
  for (std::size_t i = 0; i < th.size(); ++i)
    for (std::size_t k = 0; k < 12; ++k) ASSERT_EQ(composed(i, k), g(i, k)) << n << " joints, element " << i << " entry " << k;

  const std::array<double, 12> I{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  for (std::size_t j = 0; j < n; ++j) {
    const chain head(std::vector<joint>(c.object.joints().begin(), c.object.joints().begin() + j + 1), I);
    // The truncated chain's entry through run_strided: its joint count is known at run time only.
    pose_batch<T> gj(th.size());
    std::vector<const T*> in;
    std::vector<T*> out;
    for (std::size_t k = 0; k <= j; ++k) in.push_back(th.plane(k));
    for (std::size_t k = 0; k < 12; ++k) out.push_back(gj.plane(k));
    run_strided("chain_fk_" + std::to_string(j + 1), th.size(), in.data(), nullptr, head.kernel_constants(T()).data(),
                out.data(), nullptr);
    for (std::size_t i = 0; i < th.size(); ++i)
      for (std::size_t k = 0; k < 12; ++k)
        ASSERT_EQ(P(i, 12 * j + k), gj(i, k)) << "frame " << j << " of " << n << " joints, element " << i << " entry " << k;
  }

  soa_batch<T, n> zero(3);
  soa_batch<T, 12 * n> Z(3);
  chain_joint_frames(c.object, zero, Z);
  const values<12> identity = values_of(Pose{});
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(Z(2, 12 * j + k), T(identity[k])) << "theta = 0, frame " << j;
}
TEST(ChainProperties, JointFramesAreForwardKinematics) {
  check_frames_are_forward_kinematics<float, 1>();
  check_frames_are_forward_kinematics<double, 1>();
  check_frames_are_forward_kinematics<float, 6>();
  check_frames_are_forward_kinematics<double, 6>();
  check_frames_are_forward_kinematics<float, 16>();
  check_frames_are_forward_kinematics<double, 16>();
}

// Central differences of the long-double reference: column i of J^s is
// log(g(theta + h e_i) g(theta)^-1) - log(g(theta - h e_i) g(theta)^-1), over 2h; of J^b the same
// with g(theta)^-1 g(theta +- h e_i). With h = 1e-6 the truncation is O(h^2) = 1e-12 times the
// chain's third derivatives (O(reach)), the rounding 1e-19 / 1e-6: the batch double Jacobian
// (error ~1e-15 per joint) must agree to 1e-10 of the reach, the float one to its own bound.
template <class T, std::size_t n>
void check_finite_differences() {
  const test_chain c = random_chain(n, 500 + n);
  const auto th = random_joint_values<T, n>(50, 600 + n);
  soa_batch<T, 6 * n> Js(th.size()), Jb(th.size());
  chain_spatial_jacobian(c.object, th, Js);
  chain_body_jacobian(c.object, th, Jb);
  const ld h = 1e-6L, scale = reach(c.reference);
  const ld tol = std::max(ld(1e-10), 2 * chain_bound<T>(n));
  ld worst_s = 0, worst_b = 0;
  for (std::size_t i = 0; i < th.size(); ++i) {
    const std::vector<ld> t = theta_at(th, i);
    const Pose g = ref::chain_forward_kinematics(c.reference, t), ginv = ref::se3_inverse(g);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<ld> up = t, down = t;
      up[j] += h, down[j] -= h;
      const Pose gu = ref::chain_forward_kinematics(c.reference, up), gd = ref::chain_forward_kinematics(c.reference, down);
      const Vec6 s = (ref::se3_log(ref::se3_compose(gu, ginv)) - ref::se3_log(ref::se3_compose(gd, ginv))) / (2 * h);
      const Vec6 b = (ref::se3_log(ref::se3_compose(ginv, gu)) - ref::se3_log(ref::se3_compose(ginv, gd))) / (2 * h);
      for (int k = 0; k < 6; ++k) {
        const ld sk = k < 3 ? scale : ld(1);
        worst_s = std::max(worst_s, std::fabs(Js(i, 6 * j + k) - s(k)) / sk);
        worst_b = std::max(worst_b, std::fabs(Jb(i, 6 * j + k) - b(k)) / sk);
      }
    }
  }
  EXPECT_LE(worst_s, tol) << "spatial Jacobian vs finite differences, " << n << " joints";
  EXPECT_LE(worst_b, tol) << "body Jacobian vs finite differences, " << n << " joints";
}
TEST(ChainProperties, JacobiansAreFiniteDifferencesOfForwardKinematics) {
  check_finite_differences<float, 1>();
  check_finite_differences<double, 1>();
  check_finite_differences<float, 6>();
  check_finite_differences<double, 6>();
  check_finite_differences<double, 16>();
}

// J^s = Ad_{g(theta)} J^b column by column, all from the batch kernels.
template <class T, std::size_t n>
void check_adjoint_relation() {
  const test_chain c = random_chain(n, 700 + n);
  const auto th = random_joint_values<T, n>(3000, 800 + n);
  soa_batch<T, 6 * n> Js(th.size()), Jb(th.size());
  pose_batch<T> g(th.size());
  chain_spatial_jacobian(c.object, th, Js);
  chain_body_jacobian(c.object, th, Jb);
  chain_forward_kinematics(c.object, th, g);
  const ld scale = reach(c.reference);
  ld worst = 0;
  for (std::size_t i = 0; i < th.size(); ++i) {
    const Pose gi = pose_of(element(g, i));
    for (std::size_t j = 0; j < n; ++j) {
      Vec6 b;
      for (int k = 0; k < 6; ++k) b(k) = Jb(i, 6 * j + k);
      const Vec6 s = ref::se3_adjoint_apply(gi, b);
      for (int k = 0; k < 6; ++k) worst = std::max(worst, std::fabs(Js(i, 6 * j + k) - s(k)) / (k < 3 ? scale : ld(1)));
    }
  }
  // Three kernels' errors (both Jacobians and g), each within the chain bound.
  EXPECT_LE(worst, 3 * chain_bound<T>(n)) << n << " joints";
}
TEST(ChainProperties, SpatialJacobianIsAdOfBodyJacobian) {
  check_adjoint_relation<float, 3>();
  check_adjoint_relation<double, 3>();
  check_adjoint_relation<float, 7>();
  check_adjoint_relation<double, 7>();
}

// The notes' two-link example (section 2.4): joint 1 about z through the origin, joint 2 about z
// through (0, l1, l0); g_ac(theta) = g_ab(theta1) g_bc(theta2) with g_ab = (Rz(theta1), (0, 0, l0)),
// g_bc = (Rz(theta2), (0, l1, l2)); the spatial Jacobian's columns (0, 0, 0, 0, 0, 1) and
// (l1 cos theta1, l1 sin theta1, 0, 0, 0, 1).
template <class T>
void check_two_link() {
  const double l0 = 0.7, l1 = 1.3, l2 = 0.4;
  const chain c({revolute_joint({0, 0, 1}, {0, 0, 0}), revolute_joint({0, 0, 1}, {0, l1, l0})},
                {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, l1, l0 + l2});
  soa_batch<T, 2> th(5);
  const T t1[] = {0, T(0.5), T(-2), T(3), T(1)}, t2[] = {0, T(1.5), T(0.25), T(-3), T(-1)};
  for (std::size_t i = 0; i < 5; ++i) th(i, 0) = t1[i], th(i, 1) = t2[i];
  pose_batch<T> g(5);
  soa_batch<T, 12> J(5);
  chain_forward_kinematics(c, th, g);
  chain_spatial_jacobian(c, th, J);
  for (std::size_t i = 0; i < 5; ++i) {
    const ld c1 = std::cos(ld(t1[i])), s1 = std::sin(ld(t1[i]));
    const Pose gab{ref::so3_exp<ld>(V3(0, 0, t1[i])), V3(0, 0, l0)}, gbc{ref::so3_exp<ld>(V3(0, 0, t2[i])), V3(0, l1, l2)};
    const values<12> want = values_of(ref::se3_compose(gab, gbc));
    for (int k = 0; k < 12; ++k) EXPECT_NEAR(g(i, k), want[k], 4 * unit_bound<T>() * 2) << "g, case " << i << " k " << k;
    const ld col1[6] = {0, 0, 0, 0, 0, 1}, col2[6] = {l1 * c1, l1 * s1, 0, 0, 0, 1};
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(J(i, k), col1[k], 4 * unit_bound<T>()) << "column 1, case " << i;
      EXPECT_NEAR(J(i, 6 + k), col2[k], 4 * unit_bound<T>() * 2) << "column 2, case " << i;
    }
  }
}
TEST(ChainProperties, NotesTwoLinkExample) {
  check_two_link<float>();
  check_two_link<double>();
}

// The UR5 of Lynch & Park, "Modern Robotics" (Cambridge University Press, 2017), Example 4.5:
// W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095 m; space screw axes
// (w; v) S1 = (0,0,1; 0,0,0), S2 = (0,1,0; -H1,0,0), S3 = (0,1,0; -H1,0,L1),
// S4 = (0,1,0; -H1,0,L1+L2), S5 = (0,0,-1; -W1,L1+L2,0), S6 = (0,1,0; H2-H1,0,L1+L2), home
// M = [-1 0 0 L1+L2; 0 0 1 W1+W2; 0 1 0 H1-H2]. The book's configuration theta2 = -pi/2,
// theta5 = pi/2 gives T = [0 -1 0 0.095; 1 0 0 0.109; 0 0 1 0.988]; theta = 0 gives M; theta1 =
// pi/2 alone turns M by Rz(pi/2) about the base axis.
template <class T>
void check_ur5() {
  const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
  auto twist = [](std::array<double, 3> w, std::array<double, 3> v) {
    return joint{joint_type::revolute, {v[0], v[1], v[2], w[0], w[1], w[2]}};
  };
  const chain ur5({twist({0, 0, 1}, {0, 0, 0}), twist({0, 1, 0}, {-H1, 0, 0}), twist({0, 1, 0}, {-H1, 0, L1}),
                   twist({0, 1, 0}, {-H1, 0, L1 + L2}), twist({0, 0, -1}, {-W1, L1 + L2, 0}),
                   twist({0, 1, 0}, {H2 - H1, 0, L1 + L2})},
                  {-1, 0, 0, 0, 0, 1, 0, 1, 0, L1 + L2, W1 + W2, H1 - H2});
  const double pi = 3.14159265358979323846;
  soa_batch<T, 6> th(3);
  const double cfg[3][6] = {{0, 0, 0, 0, 0, 0}, {0, -pi / 2, 0, 0, pi / 2, 0}, {pi / 2, 0, 0, 0, 0, 0}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 6; ++k) th(i, k) = static_cast<T>(cfg[i][k]);
  const double want[3][12] = {
      {-1, 0, 0, 0, 0, 1, 0, 1, 0, L1 + L2, W1 + W2, H1 - H2},
      {0, -1, 0, 1, 0, 0, 0, 0, 1, 0.095, 0.109, 0.988},
      {0, 0, -1, -1, 0, 0, 0, 1, 0, -(W1 + W2), L1 + L2, H1 - H2}};
  pose_batch<T> g(3);
  chain_forward_kinematics(ur5, th, g);
  // Float: pi/2 rounds to float (error 4e-8 rad), moving entries by up to (reach 1 m) x that.
  const double tol = sizeof(T) == 4 ? 1e-6 : 1e-14;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 12; ++k) EXPECT_NEAR(g(i, k), want[i][k], tol) << "configuration " << i << " entry " << k;
}
TEST(ChainProperties, PublishedUr5Poses) {
  check_ur5<float>();
  check_ur5<double>();
}

TEST(ChainArguments, ChainsAreChecked) {
  const std::array<double, 12> I{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  auto expect_error = [&](std::vector<joint> j, const std::array<double, 12>& home, const std::string& needle) {
    try {
      chain c(std::move(j), home);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error({}, I, "1 to 16 joints");
  expect_error(std::vector<joint>(17, revolute_joint({0, 0, 1}, {0, 0, 0})), I, "not 17");
  expect_error({revolute_joint({0, 0, 1.1}, {0, 0, 0})}, I, "joint 0 (revolute): |w|");
  expect_error({revolute_joint({0, 0, 1}, {0, 0, 0}), joint{joint_type::revolute, {0, 0, 1, 0, 0, 1}}}, I,
               "joint 1 (revolute): w.v");
  expect_error({joint{joint_type::prismatic, {1, 0, 0, 0, 0, 1}}}, I, "joint 0 (prismatic): w must be 0");
  expect_error({prismatic_joint({2, 0, 0})}, I, "joint 0 (prismatic): |v|");
  expect_error({joint{joint_type::screw, {0, 0, 0, 0, 0, 0}}}, I, "joint 0 (screw): |w|");
  expect_error({joint{joint_type::revolute, {NAN, 0, 0, 0, 0, 1}}}, I, "non-finite");
  expect_error({revolute_joint({0, 0, 1}, {0, 0, 0})}, {2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "'home'");
  // theta's planes must be the chain's joints.
  const chain two({revolute_joint({0, 0, 1}, {0, 0, 0}), prismatic_joint({1, 0, 0})}, I);
  soa_batch<float, 3> th(4);
  pose_batch<float> g(4);
  try {
    chain_forward_kinematics(two, th, g);
    ADD_FAILURE() << "no error";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("the chain has 2 joints but 'theta' has 3 planes"), std::string::npos) << e.what();
  }
  soa_batch<float, 2> th2(4);
  pose_batch<float> g3(3);
  EXPECT_THROW(chain_forward_kinematics(two, th2, g3), error);
  // theta = 0 gives the home pose exactly (prismatic: p = 0 v; revolute: sin 0 = 0, 1 - cos 0 = 0).
  for (std::size_t i = 0; i < 4; ++i) th2(i, 0) = th2(i, 1) = 0;
  chain_forward_kinematics(two, th2, g);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(g(3, k), float(I[k]));
}

}  // namespace
}  // namespace rigidbatch::test
