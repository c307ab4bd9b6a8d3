// Grasp maps: the net wrench of k = 1..8 contacts against the long-double reference on every ISA,
// per-element and fixed contact poses; the fixed form against the per-element one bit for bit;
// NaN/Inf isolation; one contact at the identity; the power of the net wrench on an object twist
// against the contacts' powers on the contact twists; a pinch in equilibrium; argument errors.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "rigidbatch/error.hpp"
#include "rigidbatch/grasp.hpp"
#include "rigidbatch/reference/grasp.hpp"
#include "support/coverage.hpp"
#include "support/screw_inputs.hpp"

namespace rigidbatch::test {
namespace {

class Grasps : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(Grasps);

// One batch of grasps: the contact poses (12 k planes) then the contact wrenches (6 k planes), so
// the per-lane poison check sees every input of an element.
template <class T, std::size_t k>
using grasp_batch = soa_batch<T, 18 * k>;

template <class T, std::size_t k>
soa_view<const T, 12 * k> poses_of(const grasp_batch<T, k>& b) {
  return components<12 * k>(b.view(), 0);
}
template <class T, std::size_t k>
soa_view<const T, 6 * k> wrenches_of(const grasp_batch<T, k>& b) {
  return components<6 * k>(b.view(), 12 * k);
}

// A contact pose: a random rotation and |p| log-uniform in 1e-3..1e3 (fingertips on objects from
// millimetres to a kilometre's scale of the frame's origin). Edge elements first: every contact at
// the identity; contacts at |p| = 1e3 exactly; random rotations at p = 0; zero wrenches; pure
// forces; pure torques.
template <class T, std::size_t k>
grasp_batch<T, k> random_grasps(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  grasp_batch<T, k> b(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < k; ++c) {
      Pose g{ref::so3_exp(r.rotation_vector(pi_ld)), r.unit_vector() * r.log_uniform(1e-3L, 1e3L)};
      if (i == 0) g = Pose{};
      if (i == 1) g.p = r.unit_vector() * ld(1e3);
      if (i == 2) g.p.setZero();
      const values<12> gv = values_of(g);
      for (std::size_t m = 0; m < 12; ++m) b(i, 12 * c + m) = static_cast<T>(gv[m]);
      for (std::size_t m = 0; m < 6; ++m) {
        ld x = r.uniform(-10, 10);
        if (i == 3 || (i == 4 && m >= 3) || (i == 5 && m < 3)) x = 0;
        b(i, 12 * k + 6 * c + m) = static_cast<T>(x);
      }
    }
  return b;
}

// The reference's net wrench of element i (from the values the kernel read) and the scales of its
// force and torque: sum |f_i| and sum (|p_i| |f_i| + |tau_i|), at least 1. R f rounds relative to
// |f|, p x (R f) relative to |p| |f|, R tau relative to |tau|; the sums add one rounding each.
struct net_wrench {
  Vec6 F;
  ld force_scale, torque_scale;
};
template <std::size_t k, std::size_t K>
net_wrench reference_net_wrench(const values<K>& pose_values, const values<6 * k>& wrench_values) {
  std::vector<Pose> g;
  std::vector<Vec6> F;
  ld fs = 0, ts = 0;
  for (std::size_t c = 0; c < k; ++c) {
    g.push_back(pose_of(pose_values, 12 * c));
    F.push_back(vec6_of(wrench_values, 6 * c));
    const ld f = F.back().head<3>().norm();
    fs += f;
    ts += g.back().p.norm() * f + F.back().tail<3>().norm();
  }
  return {ref::grasp_wrench(g, F), std::max(ld(1), fs), std::max(ld(1), ts)};
}
template <class T, std::size_t k>
net_wrench reference_at(const grasp_batch<T, k>& b, std::size_t i) {
  const values<18 * k> v = element(b, i);
  values<6 * k> w;
  std::copy(v.begin() + 12 * k, v.end(), w.begin());
  return reference_net_wrench<k>(v, w);
}

// Each contact adds its rounding to the sums: unit_bound (DESIGN.md §4) per contact.
template <class T>
ld grasp_bound(std::size_t k) {
  return unit_bound<T>() * ld(k);
}

template <class T>
worst_case compare_net_wrench(const soa_batch<T, 6>& got, const std::vector<net_wrench>& want, std::size_t n) {
  worst_case w;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t m = 0; m < 6; ++m) {
      const ld e = std::fabs(got(i, m) - want[i].F(m)) / (m < 3 ? want[i].force_scale : want[i].torque_scale);
      if (!(e <= w.error)) w = {std::isnan(e) ? inf_ld : e, i, m, ld(got(i, m)), want[i].F(m)};
    }
  return w;
}

template <class T, std::size_t k>
void check_grasp(const std::string& isa) {
  const std::size_t w = register_width<T>(isa);
  const std::size_t count = k == 8 ? large_odd_size : 200;
  const auto b = random_grasps<T, k>(count, 1000 + k);
  std::vector<net_wrench> want;
  for (std::size_t i = 0; i < count; ++i) want.push_back(reference_at<T, k>(b, i));

  // Per-element contact poses, at the driver's sizes.
  std::vector<std::size_t> sizes = {0, 1, w - 1, w, w + 1, 3 * w + 5};
  sizes.push_back(count);
  for (std::size_t size : sizes) {
    const auto x = prefix(b, size);
    soa_batch<T, 6> F(size);
    grasp_wrench(poses_of<T, k>(x), wrenches_of<T, k>(x), F);
    const worst_case e = compare_net_wrench(F, want, size);
    if (size == count) log_accuracy<T>("grasp_wrench_" + std::to_string(k), e.error);
    EXPECT_LE(e.error, grasp_bound<T>(k)) << k << " contacts, size " << size << ": " << e.describe();
  }

  // Fixed contact poses: those of element j for every element, j random and the identity grasp,
  // over whole registers and a tail (the driver's paths are the per-element form's).
  const std::size_t fixed_count = std::min(count, std::size_t(1003));
  for (std::size_t j : {std::size_t(0), std::size_t(7)}) {
    T g[12 * k];
    for (std::size_t m = 0; m < 12 * k; ++m) g[m] = b(j, m);
    grasp_batch<T, k> same = prefix(b, fixed_count);
    for (std::size_t i = 0; i < fixed_count; ++i)
      for (std::size_t m = 0; m < 12 * k; ++m) same(i, m) = g[m];
    soa_batch<T, 6> fixed(fixed_count), per_element(fixed_count);
    grasp_wrench(g, wrenches_of<T, k>(same), fixed);
    grasp_wrench(poses_of<T, k>(same), wrenches_of<T, k>(same), per_element);
    std::vector<net_wrench> want_fixed;
    for (std::size_t i = 0; i < fixed_count; ++i) want_fixed.push_back(reference_at<T, k>(same, i));
    const worst_case e = compare_net_wrench(fixed, want_fixed, fixed_count);
    if (j == 7) log_accuracy<T>("grasp_wrench_fixed_" + std::to_string(k), e.error);
    EXPECT_LE(e.error, grasp_bound<T>(k)) << k << " fixed contacts of element " << j << ": " << e.describe();
    for (std::size_t i = 0; i < fixed_count; ++i)
      for (std::size_t m = 0; m < 6; ++m)
        ASSERT_TRUE(same_bits(&fixed(i, m), &per_element(i, m), 1))
            << "fixed and per-element poses differ at element " << i << " component " << m;
  }

  // NaN and Inf stay in their lane, from every pose and wrench component.
  auto kernel = [](const grasp_batch<T, k>& in, soa_batch<T, 6>& out) {
    grasp_wrench(poses_of<T, k>(in), wrenches_of<T, k>(in), out);
  };
  expect_poison_stays_in_lane<T, 6>(prefix(b, 64), kernel);
  T g0[12 * k];
  for (std::size_t m = 0; m < 12 * k; ++m) g0[m] = b(7, m);
  auto fixed_kernel = [&g0](const soa_batch<T, 6 * k>& in, soa_batch<T, 6>& out) { grasp_wrench(g0, in, out); };
  soa_batch<T, 6 * k> F64(64);
  for (std::size_t i = 0; i < 64; ++i)
    for (std::size_t m = 0; m < 6 * k; ++m) F64(i, m) = b(i, 12 * k + m);
  expect_poison_stays_in_lane<T, 6>(F64, fixed_kernel);
}

template <class T, std::size_t... k>
void for_every_contact_count(const std::string& isa, std::index_sequence<k...>) {
  (check_grasp<T, k + 1>(isa), ...);
}

#define RB_GRASP_LIST(prefix) \
  prefix "1", prefix "2", prefix "3", prefix "4", prefix "5", prefix "6", prefix "7", prefix "8"
RIGIDBATCH_COVERS(Grasps, NetWrenchMatchesReference, RB_GRASP_LIST("grasp_wrench_"),
                  RB_GRASP_LIST("grasp_wrench_fixed_"));
TEST_P(Grasps, NetWrenchMatchesReference) {
  for_every_contact_count<float>(GetParam(), std::make_index_sequence<8>());
  for_every_contact_count<double>(GetParam(), std::make_index_sequence<8>());
}

// ---- properties ---------------------------------------------------------------------------------

// One contact whose frame is the object's: R = I, p = 0 gives (1 f + 0 + 0, 0 x f + tau) exactly.
template <class T>
void check_identity_contact() {
  const auto b = random_grasps<T, 1>(50, 5);
  grasp_batch<T, 1> x = b;
  const values<12> I = values_of(Pose{});
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t m = 0; m < 12; ++m) x(i, m) = static_cast<T>(I[m]);
  soa_batch<T, 6> F(x.size()), Ff(x.size());
  grasp_wrench(poses_of<T, 1>(x), wrenches_of<T, 1>(x), F);
  T g[12];
  for (std::size_t m = 0; m < 12; ++m) g[m] = static_cast<T>(I[m]);
  grasp_wrench(g, wrenches_of<T, 1>(x), Ff);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t m = 0; m < 6; ++m) {
      EXPECT_EQ(F(i, m), x(i, 12 + m)) << "element " << i << " component " << m;
      EXPECT_EQ(Ff(i, m), x(i, 12 + m)) << "fixed, element " << i << " component " << m;
    }
}
TEST(GraspProperties, OneContactAtTheIdentityIsItsWrench) {
  check_identity_contact<float>();
  check_identity_contact<double>();
}

// Duality: an object twist V_o moves contact frame i with the body twist V_i = Ad_{g_oc_i^-1} V_o,
// and the net wrench does the work of the contact wrenches, F_o . V_o = sum_i F_c_i . V_i (the
// definition of the grasp map as the transpose of the contact-velocity map). Both sides in long
// double from the reference's adjoint; the kernel's F_o enters with its own error (grasp_bound
// relative to the force and torque scales times |V_o|).
template <class T, std::size_t k>
void check_power() {
  const auto b = random_grasps<T, k>(200, 40 + k);
  soa_batch<T, 6> F(b.size());
  grasp_wrench(poses_of<T, k>(b), wrenches_of<T, k>(b), F);
  Random r(90 + k);
  ld worst = 0;
  for (std::size_t i = 6; i < b.size(); ++i) {
    Vec6 V;
    V << r.unit_vector(), r.unit_vector();
    const values<18 * k> v = element(b, i);
    ld contacts = 0, scale = 0;
    for (std::size_t c = 0; c < k; ++c) {
      const Pose g = pose_of(v, 12 * c);
      const Vec6 Fc = vec6_of(v, 12 * k + 6 * c);
      contacts += Fc.dot(ref::se3_adjoint(ref::se3_inverse(g)) * V);
      scale += Fc.head<3>().norm() * (1 + g.p.norm()) + Fc.tail<3>().norm();
    }
    const values<6> Fo = element(F, i);
    const ld net = vec6_of(Fo).dot(V);
    worst = std::max(worst, std::fabs(net - contacts) / std::max(ld(1), scale));
  }
  // Each of the six components of F_o is within grasp_bound of its scale (at most `scale`) and
  // meets a component of V_o of size at most 1.
  EXPECT_LE(worst, 6 * grasp_bound<T>(k)) << k << " contacts";
}
TEST(GraspProperties, NetWrenchDoesTheContactsWork) {
  check_power<float, 1>();
  check_power<double, 1>();
  check_power<float, 3>();
  check_power<double, 3>();
  check_power<float, 8>();
  check_power<double, 8>();
}

// A pinch: two fingers at (+-r, 0, 0) whose contact frames' z axes point into the object, each
// pressing with normal force n along its z: the forces cancel and neither has a moment about the
// origin, exactly (every rotation entry is 0 or +-1). A third contact on top adds its own weight-like
// force and the moment of its offset.
template <class T>
void check_pinch() {
  const T r = T(0.04), n = T(12.5);
  // The columns of R are the contact axes in the object frame. Finger at +x: z_c = -x_o, x_c = z_o,
  // y_c = z_c x x_c = y_o; finger at -x: z_c = x_o, x_c = -z_o, y_c = y_o.
  const T right[12] = {0, 0, -1, 0, 1, 0, 1, 0, 0, r, 0, 0};
  const T left[12] = {0, 0, 1, 0, 1, 0, -1, 0, 0, -r, 0, 0};
  const T top[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, T(0.5), 0, T(0.25)};
  soa_batch<T, 36> g(3);
  soa_batch<T, 18> F(3);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t m = 0; m < 12; ++m) g(i, m) = right[m], g(i, 12 + m) = left[m], g(i, 24 + m) = top[m];
    for (std::size_t m = 0; m < 18; ++m) F(i, m) = 0;
    F(i, 2) = F(i, 8) = n;
  }
  F(1, 12 + 2) = T(-2);  // the top contact pushes down along its z (the object's z)
  soa_batch<T, 6> Fo(3);
  grasp_wrench(g, F, Fo);
  for (std::size_t m = 0; m < 6; ++m) EXPECT_EQ(Fo(0, m), T(0)) << "pinch, component " << m;
  const T want[6] = {0, 0, -2, 0, T(2 * 0.5), 0};  // p x f = (0.5, 0, 0.25) x (0, 0, -2) = (0, 1, 0)
  for (std::size_t m = 0; m < 6; ++m) EXPECT_EQ(Fo(1, m), want[m]) << "pinch and top, component " << m;
}
TEST(GraspProperties, PinchIsInEquilibrium) {
  check_pinch<float>();
  check_pinch<double>();
}

TEST(GraspArguments, SizesAreChecked) {
  soa_batch<float, 24> g(5);
  soa_batch<float, 12> F(4);
  soa_batch<float, 6> Fo(5);
  try {
    grasp_wrench(g, F, Fo);
    ADD_FAILURE() << "no error";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("rigidbatch::grasp_wrench: 'F_c' has 4 elements but 'g_oc' has 5"),
              std::string::npos)
        << e.what();
  }
  const float g1[24] = {};
  soa_batch<double, 6> Fd(5);
  soa_batch<double, 12> Fc(4);
  const double gd[24] = {};
  EXPECT_THROW(grasp_wrench(gd, Fc, Fd), error);
  soa_batch<float, 12> Fc5(5);
  EXPECT_NO_THROW(grasp_wrench(g1, Fc5, Fo));
}

}  // namespace
}  // namespace rigidbatch::test
