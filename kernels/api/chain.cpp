// Chains: the chain object's checks and the constants it gives the kernels, and the entry points
// for each number of joints (kernels/chain/ops.def), which check the chain against theta.
#include "rigidbatch/chain.hpp"

#include <cmath>
#include <initializer_list>
#include <string>

#include "api/checked_call.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch {
namespace {
using detail::checked_call;
using detail::in;
using detail::kernel_table;
using detail::op_entry;
using detail::out;
using V3 = std::array<double, 3>;

constexpr double unit_tolerance = 1e-6;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

[[noreturn]] void fail(const std::string& what) { throw error("rigidbatch::chain: " + what); }

const char* type_name(joint_type t) {
  return t == joint_type::revolute ? "revolute" : t == joint_type::prismatic ? "prismatic" : "screw";
}

void check_joint(const joint& j, std::size_t i) {
  const std::string name = "joint " + std::to_string(i) + " (" + type_name(j.type) + ")";
  for (double x : j.twist)
    if (!std::isfinite(x)) fail(name + " has a non-finite twist component");
  const V3 v{j.twist[0], j.twist[1], j.twist[2]}, w{j.twist[3], j.twist[4], j.twist[5]};
  switch (j.type) {
    case joint_type::revolute:
      if (std::fabs(norm(w) - 1) > unit_tolerance) fail(name + ": |w| = " + std::to_string(norm(w)) + ", not 1");
      if (std::fabs(dot(w, v)) > unit_tolerance * std::max(1.0, norm(v)))
        fail(name + ": w.v = " + std::to_string(dot(w, v)) + ", not 0 (a revolute twist is (-w x q, w))");
      break;
    case joint_type::prismatic:
      if (norm(w) != 0) fail(name + ": w must be 0");
      if (std::fabs(norm(v) - 1) > unit_tolerance) fail(name + ": |v| = " + std::to_string(norm(v)) + ", not 1");
      break;
    case joint_type::screw:
      if (std::fabs(norm(w) - 1) > unit_tolerance) fail(name + ": |w| = " + std::to_string(norm(w)) + ", not 1");
      break;
    default:
      fail(name + ": unknown joint type");
  }
}

void check_home(const std::array<double, 12>& g) {
  for (double x : g)
    if (!std::isfinite(x)) fail("'home' has a non-finite value");
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      double s = 0;
      for (int r = 0; r < 3; ++r) s += g[3 * r + i] * g[3 * r + k];
      worst = std::max(worst, std::fabs(s - (i == k ? 1 : 0)));
    }
  const double det = g[0] * (g[4] * g[8] - g[5] * g[7]) - g[1] * (g[3] * g[8] - g[5] * g[6]) +
                     g[2] * (g[3] * g[7] - g[4] * g[6]);
  if (worst > unit_tolerance || std::fabs(det - 1) > unit_tolerance)
    fail("'home' rotation is not orthonormal with det 1 (|R^T R - I| = " + std::to_string(worst) +
         ", det = " + std::to_string(det) + ")");
}

// The constants of chain/joint_exp.hpp: w, v, d, e1 = w x (w x v), e2 = w x e1.
void append_constants(const joint& j, std::vector<double>& k) {
  const V3 v{j.twist[0], j.twist[1], j.twist[2]}, w{j.twist[3], j.twist[4], j.twist[5]};
  V3 d{0, 0, 0};
  if (j.type == joint_type::prismatic) d = v;
  if (j.type == joint_type::screw) {
    const double h = dot(w, v);
    d = {h * w[0], h * w[1], h * w[2]};
  }
  const V3 e1 = cross(w, cross(w, v)), e2 = cross(w, e1);
  for (const V3* x : std::initializer_list<const V3*>{&w, &v, &d, &e1, &e2}) k.insert(k.end(), x->begin(), x->end());
}

template <class T, std::size_t n>
void run_chain(const char* function, op_entry<T> kernel_table<T>::*entry, const chain& c,
               soa_view<const T, n> theta, const detail::output_arg<T>& output) {
  if (c.size() != n)
    throw error(std::string("rigidbatch::") + function + ": the chain has " + std::to_string(c.size()) +
                " joints but 'theta' has " + std::to_string(n) + " planes");
  checked_call<T>(function, entry, {in("theta", theta)}, {output}, c.kernel_constants(T()).data());
}

}  // namespace

joint revolute_joint(const V3& w, const V3& q) {
  const V3 v = cross(q, w);  // -w x q
  return {joint_type::revolute, {v[0], v[1], v[2], w[0], w[1], w[2]}};
}
joint prismatic_joint(const V3& v) { return {joint_type::prismatic, {v[0], v[1], v[2], 0, 0, 0}}; }
joint screw_joint(const V3& w, const V3& q, double pitch) {
  const V3 v = cross(q, w);
  return {joint_type::screw,
          {v[0] + pitch * w[0], v[1] + pitch * w[1], v[2] + pitch * w[2], w[0], w[1], w[2]}};
}

chain::chain(std::vector<joint> joints, const std::array<double, 12>& home) : joints_(std::move(joints)), home_(home) {
  if (joints_.empty() || joints_.size() > max_chain_joints)
    fail("a chain has 1 to " + std::to_string(max_chain_joints) + " joints, not " + std::to_string(joints_.size()));
  for (std::size_t i = 0; i < joints_.size(); ++i) check_joint(joints_[i], i);
  check_home(home_);
  for (const joint& j : joints_) append_constants(j, f64_);
  f64_.insert(f64_.end(), home_.begin(), home_.end());
  f32_.assign(f64_.begin(), f64_.end());
}

#define RB_CHAIN_DEFINE(n, T)                                                                                  \
  void chain_forward_kinematics(const chain& c, soa_view<const T, n> theta, pose_view<T> g) {                 \
    run_chain<T, n>("chain_forward_kinematics", &kernel_table<T>::chain_fk_##n, c, theta, out("g", g));       \
  }                                                                                                            \
  void chain_spatial_jacobian(const chain& c, soa_view<const T, n> theta, soa_view<T, 6 * (n)> J) {           \
    run_chain<T, n>("chain_spatial_jacobian", &kernel_table<T>::chain_spatial_jacobian_##n, c, theta, out("J", J)); \
  }                                                                                                            \
  void chain_body_jacobian(const chain& c, soa_view<const T, n> theta, soa_view<T, 6 * (n)> J) {              \
    run_chain<T, n>("chain_body_jacobian", &kernel_table<T>::chain_body_jacobian_##n, c, theta, out("J", J));  \
  }                                                                                                            \
  void chain_joint_frames(const chain& c, soa_view<const T, n> theta, soa_view<T, 12 * (n)> P) {              \
    run_chain<T, n>("chain_joint_frames", &kernel_table<T>::chain_frames_##n, c, theta, out("P", P));         \
  }
#define RB_CHAIN_DEFINE_BOTH(n) RB_CHAIN_DEFINE(n, float) RB_CHAIN_DEFINE(n, double)
RB_CHAIN_DEFINE_BOTH(1)
RB_CHAIN_DEFINE_BOTH(2)
RB_CHAIN_DEFINE_BOTH(3)
RB_CHAIN_DEFINE_BOTH(4)
RB_CHAIN_DEFINE_BOTH(5)
RB_CHAIN_DEFINE_BOTH(6)
RB_CHAIN_DEFINE_BOTH(7)
RB_CHAIN_DEFINE_BOTH(8)
RB_CHAIN_DEFINE_BOTH(9)
RB_CHAIN_DEFINE_BOTH(10)
RB_CHAIN_DEFINE_BOTH(11)
RB_CHAIN_DEFINE_BOTH(12)
RB_CHAIN_DEFINE_BOTH(13)
RB_CHAIN_DEFINE_BOTH(14)
RB_CHAIN_DEFINE_BOTH(15)
RB_CHAIN_DEFINE_BOTH(16)
#undef RB_CHAIN_DEFINE_BOTH
#undef RB_CHAIN_DEFINE

}  // namespace rigidbatch
