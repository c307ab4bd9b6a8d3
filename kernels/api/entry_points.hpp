#pragma once
// Public entry points that only check their SoA views and run the kernel-table entry, written
// once for both scalar types: RB_SOA_2_1(so3_compose, rot3, A, rot3, B, rot3, R) defines
//   void so3_compose(const_rot3_view<T> A, const_rot3_view<T> B, rot3_view<T> R)
// for T = float and double, which checks A, B and R by those names and runs
// kernel_table<T>::so3_compose. Use inside namespace rigidbatch.
#include <array>
#include <cstddef>

#include "api/checked_call.hpp"

#define RB_FOR_FLOAT_AND_DOUBLE(M, ...) M(float, __VA_ARGS__) M(double, __VA_ARGS__)

#define RB_SOA_1_1_T(T, name, In, a, Out, b)                                                          \
  void name(const_##In##_view<T> a, Out##_view<T> b) {                                                \
    detail::checked_call<T>(#name, &detail::kernel_table<T>::name, {detail::in(#a, a)}, {detail::out(#b, b)}); \
  }
#define RB_SOA_1_1(...) RB_FOR_FLOAT_AND_DOUBLE(RB_SOA_1_1_T, __VA_ARGS__)

#define RB_SOA_2_1_T(T, name, In1, a, In2, b, Out, c)                                                 \
  void name(const_##In1##_view<T> a, const_##In2##_view<T> b, Out##_view<T> c) {                      \
    detail::checked_call<T>(#name, &detail::kernel_table<T>::name, {detail::in(#a, a), detail::in(#b, b)}, \
                            {detail::out(#c, c)});                                                    \
  }
#define RB_SOA_2_1(...) RB_FOR_FLOAT_AND_DOUBLE(RB_SOA_2_1_T, __VA_ARGS__)

// One set of N scalars shared by the whole batch (a rotation, a pose, a quaternion), passed to
// the kernel-table entry `entry` as its uniforms.
#define RB_UNIFORM_1_1_T(T, name, entry, N, u, In, a, Out, b)                                        \
  void name(const T(&u)[N], const_##In##_view<T> a, Out##_view<T> b) {                                \
    detail::checked_call<T>(#name, &detail::kernel_table<T>::entry, {detail::in(#a, a)}, {detail::out(#b, b)}, u); \
  }
#define RB_UNIFORM_1_1(...) RB_FOR_FLOAT_AND_DOUBLE(RB_UNIFORM_1_1_T, __VA_ARGS__)

namespace rigidbatch::detail {

// A cloud of n xyz structs of `stride` scalars (packed xyz: 3) under one map given by its
// uniforms u (a rotation, a pose): the input p and the output q seen as three strided planes.
template <class T, std::size_t N>
void run_on_cloud(const char* function, kernel_fn<T> kernel_table<T>::*entry, const T (&u)[N], const T* p, T* q,
                  std::size_t n, std::size_t stride) {
  check_stride(function, stride, 3);
  constexpr std::array<std::size_t, 3> xyz{0, 1, 2};
  checked_call<T>(function, entry, {in("p", aos_planes<const T, 3>(p, n, stride, xyz))},
                  {out("q", aos_planes<T, 3>(q, n, stride, xyz))}, u);
}

}  // namespace rigidbatch::detail
