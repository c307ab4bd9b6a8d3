// Quaternion layout conversions: an array of x y z w structs seen as four strided planes (w at
// offset 3, x y z at 0 1 2), copied through the driver's staged path, which transposes whole
// structs of four in registers and streams large outputs.
#include "rigidbatch/quat_layout.hpp"

#include <array>

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {

// quat plane k (w, x, y, z) within an x y z w struct.
constexpr std::array<std::size_t, 4> wxyz_in_xyzw{3, 0, 1, 2};

template <class T>
void from_xyzw(const T* a, std::size_t n, quat_view<T> q, std::size_t stride) {
  detail::check_stride("quat_from_xyzw", stride, 4);
  detail::checked_call<T>("quat_from_xyzw", &detail::kernel_table<T>::copy4,
                          {detail::in("xyzw", detail::aos_planes<const T, 4>(a, n, stride, wxyz_in_xyzw))},
                          {detail::out("q", q)});
}
template <class T>
void to_xyzw(const_quat_view<T> q, T* a, std::size_t stride) {
  detail::check_stride("quat_to_xyzw", stride, 4);
  detail::checked_call<T>("quat_to_xyzw", &detail::kernel_table<T>::copy4, {detail::in("q", q)},
                          {detail::out("xyzw", detail::aos_planes<T, 4>(a, q.size, stride, wxyz_in_xyzw))});
}

}  // namespace

void quat_from_xyzw(const float* xyzw, std::size_t n, quat_view<float> q, std::size_t stride) { from_xyzw(xyzw, n, q, stride); }
void quat_from_xyzw(const double* xyzw, std::size_t n, quat_view<double> q, std::size_t stride) { from_xyzw(xyzw, n, q, stride); }
void quat_to_xyzw(const_quat_view<float> q, float* xyzw, std::size_t stride) { to_xyzw(q, xyzw, stride); }
void quat_to_xyzw(const_quat_view<double> q, double* xyzw, std::size_t stride) { to_xyzw(q, xyzw, stride); }

}  // namespace rigidbatch
