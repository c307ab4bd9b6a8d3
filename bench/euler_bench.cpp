// Euler-angle rows (xyz and zyx, to and from matrices and quaternions) beside the reference and
// the Eigen way: products of AngleAxis for angles -> R / q, Matrix3::eulerAngles for R -> angles
// (through toRotationMatrix for q -> angles).
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <vector>

#include "rigidbatch/euler.hpp"
#include "rigidbatch/reference/euler.hpp"
#include "support/aos_loop.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

// Eigen's eulerAngles returns the first angle in [0, pi]; ours have the middle one in
// [-pi/2, pi/2]. The other triple of the same rotation: (a + pi, pi - b, c + pi), wrapped.
template <class T>
V3<T> canonical(const V3<T>& e) {
  if (std::fabs(e(1)) <= T(M_PI / 2)) return e;
  auto wrap = [](T a) { return a > T(M_PI) ? a - T(2 * M_PI) : a < -T(M_PI) ? a + T(2 * M_PI) : a; };
  return V3<T>(wrap(e(0) + T(M_PI)), (e(1) > 0 ? T(M_PI) : -T(M_PI)) - e(1), wrap(e(2) + T(M_PI)));
}


struct xyz {
  static constexpr const char* name = "xyz";
  static constexpr int a0 = 0, a1 = 1, a2 = 2;
  template <class T> static void to_rot3(const_vec3_view<T> e, rot3_view<T> R) { euler_xyz_to_rot3(e, R); }
  template <class T> static void from_rot3(const_rot3_view<T> R, vec3_view<T> e) { rot3_to_euler_xyz(R, e); }
  template <class T> static void to_quat(const_vec3_view<T> e, quat_view<T> q) { euler_xyz_to_quat(e, q); }
  template <class T> static void from_quat(const_quat_view<T> q, vec3_view<T> e) { quat_to_euler_xyz(q, e); }
  template <class T> static M3<T> ref_to_rot3(const V3<T>& e) { return reference::euler_xyz_to_rot3<T>(e); }
  template <class T> static V4<T> ref_to_quat(const V3<T>& e) { return reference::euler_xyz_to_quat<T>(e); }
  template <class T> static V3<T> ref_from_rot3(const M3<T>& R) { return reference::rot3_to_euler_xyz<T>(R); }
  template <class T> static V3<T> ref_from_quat(const V4<T>& q) { return reference::quat_to_euler_xyz<T>(q); }
};
struct zyx {
  static constexpr const char* name = "zyx";
  static constexpr int a0 = 2, a1 = 1, a2 = 0;
  template <class T> static void to_rot3(const_vec3_view<T> e, rot3_view<T> R) { euler_zyx_to_rot3(e, R); }
  template <class T> static void from_rot3(const_rot3_view<T> R, vec3_view<T> e) { rot3_to_euler_zyx(R, e); }
  template <class T> static void to_quat(const_vec3_view<T> e, quat_view<T> q) { euler_zyx_to_quat(e, q); }
  template <class T> static void from_quat(const_quat_view<T> q, vec3_view<T> e) { quat_to_euler_zyx(q, e); }
  template <class T> static M3<T> ref_to_rot3(const V3<T>& e) { return reference::euler_zyx_to_rot3<T>(e); }
  template <class T> static V4<T> ref_to_quat(const V3<T>& e) { return reference::euler_zyx_to_quat<T>(e); }
  template <class T> static V3<T> ref_from_rot3(const M3<T>& R) { return reference::rot3_to_euler_zyx<T>(R); }
  template <class T> static V3<T> ref_from_quat(const V4<T>& q) { return reference::quat_to_euler_zyx<T>(q); }
};

// The Eigen way to build R or q from three angles about the convention's axes.
template <class C, class T>
Q<T> eigen_quat(const V3<T>& e) {
  const V3<T> axis[3] = {V3<T>::UnitX(), V3<T>::UnitY(), V3<T>::UnitZ()};
  return Q<T>(Eigen::AngleAxis<T>(e(0), axis[C::a0]) * Eigen::AngleAxis<T>(e(1), axis[C::a1]) *
              Eigen::AngleAxis<T>(e(2), axis[C::a2]));
}

template <class C, class T>
void register_convention() {
  const std::string prefix = std::string("euler_") + C::name;
  auto angles_aos = [](const soa_batch<T, 3>& in) {
    std::vector<V3<T>> e(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) e[i] = vec3_at(in, i);
    return e;
  };

  soa_op<T, 3, 9> to_rot3;
  to_rot3.name = prefix + "_to_rot3";
  to_rot3.make_input = [](std::size_t n, std::uint64_t s) { return random_euler_angles<T>(n, s); };
  to_rot3.rigidbatch = [](const auto& in, auto& out) { C::template to_rot3<T>(in, out); };
  to_rot3.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_mat3(out, i, C::template ref_to_rot3<T>(vec3_at(in, i)));
  };
  to_rot3.eigen = [angles_aos](const auto& in) {
    return aos_loop<T, 9, V3<T>, M3<T>>(
        angles_aos(in), [](const V3<T>& e) { return eigen_quat<C, T>(e).toRotationMatrix(); },
        [](auto& out, std::size_t i, const M3<T>& R) { put_mat3(out, i, R); });
  };
  register_op(to_rot3);

  soa_op<T, 3, 4> to_quat;
  to_quat.name = prefix + "_to_quat";
  to_quat.make_input = [](std::size_t n, std::uint64_t s) { return random_euler_angles<T>(n, s); };
  to_quat.rigidbatch = [](const auto& in, auto& out) { C::template to_quat<T>(in, out); };
  to_quat.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_vec4(out, i, C::template ref_to_quat<T>(vec3_at(in, i)));
  };
  to_quat.eigen = [angles_aos](const auto& in) {
    return aos_loop<T, 4, V3<T>, Q<T>>(
        angles_aos(in), [](const V3<T>& e) { return eigen_quat<C, T>(e); },
        [](auto& out, std::size_t i, const Q<T>& q) { put_vec4(out, i, V4<T>(q.w(), q.x(), q.y(), q.z())); });
  };
  register_op(to_quat);

  soa_op<T, 9, 3> from_rot3;
  from_rot3.name = std::string("rot3_to_euler_") + C::name;
  from_rot3.make_input = [](std::size_t n, std::uint64_t s) {
    const auto e = random_euler_angles<double>(n, s);
    soa_batch<T, 9> R(n);
    for (std::size_t i = 0; i < n; ++i) put_mat3(R, i, C::template ref_to_rot3<double>(vec3_at(e, i)).template cast<T>().eval());
    return R;
  };
  from_rot3.rigidbatch = [](const auto& in, auto& out) { C::template from_rot3<T>(in, out); };
  from_rot3.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_vec3(out, i, C::template ref_from_rot3<T>(mat3_at(in, i)));
  };
  from_rot3.eigen = [](const auto& in) {
    std::vector<M3<T>> R(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) R[i] = mat3_at(in, i);
    return aos_loop<T, 3, M3<T>, V3<T>>(
        std::move(R), [](const M3<T>& m) { return V3<T>(m.eulerAngles(C::a0, C::a1, C::a2)); },
        [](auto& out, std::size_t i, const V3<T>& e) { put_vec3(out, i, canonical(e)); });
  };
  register_op(from_rot3);

  soa_op<T, 4, 3> from_quat;
  from_quat.name = std::string("quat_to_euler_") + C::name;
  from_quat.make_input = [](std::size_t n, std::uint64_t s) {
    const auto e = random_euler_angles<double>(n, s);
    soa_batch<T, 4> q(n);
    for (std::size_t i = 0; i < n; ++i) put_vec4(q, i, C::template ref_to_quat<double>(vec3_at(e, i)).template cast<T>().eval());
    return q;
  };
  from_quat.rigidbatch = [](const auto& in, auto& out) { C::template from_quat<T>(in, out); };
  from_quat.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i)
      put_vec3(out, i, C::template ref_from_quat<T>(V4<T>(in(i, 0), in(i, 1), in(i, 2), in(i, 3))));
  };
  from_quat.eigen = [](const auto& in) {
    std::vector<Q<T>> q(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) q[i] = Q<T>(in(i, 0), in(i, 1), in(i, 2), in(i, 3));
    return aos_loop<T, 3, Q<T>, V3<T>>(
        std::move(q), [](const Q<T>& x) { return V3<T>(x.toRotationMatrix().eulerAngles(C::a0, C::a1, C::a2)); },
        [](auto& out, std::size_t i, const V3<T>& e) { put_vec3(out, i, canonical(e)); });
  };
  register_op(from_quat);
}

}  // namespace

RIGIDBATCH_BENCHMARKS(euler) {
  register_convention<xyz, float>();
  register_convention<xyz, double>();
  register_convention<zyx, float>();
  register_convention<zyx, double>();
}

}  // namespace rigidbatch::bench
