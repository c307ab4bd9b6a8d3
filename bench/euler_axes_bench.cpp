// Rows of the ten Euler sequences beyond xyz and zyx (rigidbatch/euler_sequences.hpp): the
// reference and rigidbatch on each ISA, at 1 Ki and 16 Ki only. Every sequence runs the same
// template as its canonical x-y-z or x-y-x form, so these rows show that no sequence is slower
// than another; the Eigen comparison, the traffic floor and the 4 Mi size are those of the xyz
// and zyx rows (bench/euler_bench.cpp), which have the same planes and the same loop.

#include "rigidbatch/euler_sequences.hpp"
#include "rigidbatch/reference/euler.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {


template <int A1, int A2, int A3, class T, class ToRot3, class FromRot3, class ToQuat, class FromQuat>
void register_sequence(const std::string& name, ToRot3 to_rot3_fn, FromRot3 from_rot3_fn, ToQuat to_quat_fn,
                       FromQuat from_quat_fn) {
  constexpr bool proper = A1 == A3;
  const std::vector<std::size_t> sizes = {1024, 16384};

  soa_op<T, 3, 9> to_rot3;
  to_rot3.name = "euler_" + name + "_to_rot3";
  to_rot3.sizes = sizes;
  to_rot3.floors = false;
  to_rot3.make_input = [](std::size_t n, std::uint64_t s) { return random_euler_angles<T>(n, s, proper); };
  to_rot3.rigidbatch = [to_rot3_fn](const auto& in, auto& out) { to_rot3_fn(in, out); };
  to_rot3.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_mat3(out, i, reference::euler_axes_to_rot3<A1, A2, A3, T>(vec3_at(in, i)));
  };
  register_op(to_rot3);

  soa_op<T, 3, 4> to_quat;
  to_quat.name = "euler_" + name + "_to_quat";
  to_quat.sizes = sizes;
  to_quat.floors = false;
  to_quat.make_input = [](std::size_t n, std::uint64_t s) { return random_euler_angles<T>(n, s, proper); };
  to_quat.rigidbatch = [to_quat_fn](const auto& in, auto& out) { to_quat_fn(in, out); };
  to_quat.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_vec4(out, i, reference::euler_axes_to_quat<A1, A2, A3, T>(vec3_at(in, i)));
  };
  register_op(to_quat);

  soa_op<T, 9, 3> from_rot3;
  from_rot3.name = "rot3_to_euler_" + name;
  from_rot3.sizes = sizes;
  from_rot3.floors = false;
  from_rot3.make_input = [](std::size_t n, std::uint64_t s) {
    const auto e = random_euler_angles<double>(n, s, proper);
    soa_batch<T, 9> R(n);
    for (std::size_t i = 0; i < n; ++i)
      put_mat3(R, i, reference::euler_axes_to_rot3<A1, A2, A3, double>(vec3_at(e, i)).template cast<T>().eval());
    return R;
  };
  from_rot3.rigidbatch = [from_rot3_fn](const auto& in, auto& out) { from_rot3_fn(in, out); };
  from_rot3.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_vec3(out, i, reference::rot3_to_euler_axes<A1, A2, A3, T>(mat3_at(in, i)));
  };
  register_op(from_rot3);

  soa_op<T, 4, 3> from_quat;
  from_quat.name = "quat_to_euler_" + name;
  from_quat.sizes = sizes;
  from_quat.floors = false;
  from_quat.make_input = [](std::size_t n, std::uint64_t s) {
    const auto e = random_euler_angles<double>(n, s, proper);
    soa_batch<T, 4> q(n);
    for (std::size_t i = 0; i < n; ++i)
      put_vec4(q, i, reference::euler_axes_to_quat<A1, A2, A3, double>(vec3_at(e, i)).template cast<T>().eval());
    return q;
  };
  from_quat.rigidbatch = [from_quat_fn](const auto& in, auto& out) { from_quat_fn(in, out); };
  from_quat.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i)
      put_vec3(out, i, reference::quat_to_euler_axes<A1, A2, A3, T>(V4<T>(in(i, 0), in(i, 1), in(i, 2), in(i, 3))));
  };
  register_op(from_quat);
}

template <class T>
void register_sequences() {
#define RB_EULER_SEQUENCE(n, a1, a2, a3)                                                                   \
  register_sequence<a1, a2, a3, T>(                                                                         \
      #n, [](const_vec3_view<T> e, rot3_view<T> R) { euler_##n##_to_rot3(e, R); },                            \
      [](const_rot3_view<T> R, vec3_view<T> e) { rot3_to_euler_##n(R, e); },                                  \
      [](const_vec3_view<T> e, quat_view<T> q) { euler_##n##_to_quat(e, q); },                                \
      [](const_quat_view<T> q, vec3_view<T> e) { quat_to_euler_##n(q, e); });
#include "rigidbatch/euler_sequences.def"
#undef RB_EULER_SEQUENCE
}

}  // namespace

RIGIDBATCH_BENCHMARKS(euler_axes) {
  register_sequences<float>();
  register_sequences<double>();
}

}  // namespace rigidbatch::bench
