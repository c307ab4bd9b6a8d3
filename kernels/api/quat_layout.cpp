// Public quaternion layout conversions: an xyzw array seen as four strided planes, copied
// through the staged driver.
#include "rigidbatch/quat_layout.hpp"

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {
using detail::aos_planes;
using detail::checked_call;
using detail::in;
using detail::kernel_table;
using detail::out;

// quat plane k (w, x, y, z) sits at offset 3, 0, 1, 2 of an xyzw struct.
constexpr std::array<std::size_t, 4> xyzw_offsets{3, 0, 1, 2};

template <class T>
void from_xyzw(const T* xyzw, std::size_t n, quat_view<T> q, std::size_t stride) {
  detail::check_stride("quat_from_xyzw", stride, 4);
  checked_call<T>("quat_from_xyzw", &kernel_table<T>::copy4,
                  {in("xyzw", aos_planes<const T, 4>(xyzw, n, stride, xyzw_offsets))}, {out("q", q)});
}
template <class T>
void to_xyzw(const_quat_view<T> q, T* xyzw, std::size_t stride) {
  detail::check_stride("quat_to_xyzw", stride, 4);
  checked_call<T>("quat_to_xyzw", &kernel_table<T>::copy4, {in("q", q)},
                  {out("xyzw", aos_planes<T, 4>(xyzw, q.size, stride, xyzw_offsets))});
}
}  // namespace

void quat_from_xyzw(const float* xyzw, std::size_t n, quat_view<float> q, std::size_t stride) { from_xyzw(xyzw, n, q, stride); }
void quat_from_xyzw(const double* xyzw, std::size_t n, quat_view<double> q, std::size_t stride) { from_xyzw(xyzw, n, q, stride); }
void quat_to_xyzw(const_quat_view<float> q, float* xyzw, std::size_t stride) { to_xyzw(q, xyzw, stride); }
void quat_to_xyzw(const_quat_view<double> q, double* xyzw, std::size_t stride) { to_xyzw(q, xyzw, stride); }

}  // namespace rigidbatch
