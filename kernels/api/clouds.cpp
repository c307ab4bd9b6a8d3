// Public entry points for array-of-structs point clouds under one pose or rotation: the cloud
// seen as three strided planes, run by the same entries as the SoA overloads (so3_apply_one,
// se3_transform_points_one). The scalars after x y z of each point are copied from p to q, as
// PCL's transformPointCloud does, so that the driver stores whole points (and can stream them).
#include <array>
#include <cstdint>
#include <string>

#include "rigidbatch/error.hpp"

#include "api/checked_call.hpp"
#include "rigidbatch/cloud.hpp"
#include "rigidbatch/so3.hpp"

namespace rigidbatch {
namespace {

// A cloud of n xyz structs of `stride` scalars (packed xyz: 3) under one map given by its
// uniforms u (a rotation, a pose): the input p and the output q seen as three strided planes.
template <class T, std::size_t N>
void run_on_cloud(const char* function, detail::op_entry<T> detail::kernel_table<T>::*entry, const T (&u)[N],
                  const T* p, T* q, std::size_t n, std::size_t stride) {
  detail::check_stride(function, stride, 3);
  constexpr std::array<std::size_t, 3> xyz{0, 1, 2};
  const detail::aos_planes<const T, 3> p_planes(p, n, stride, xyz);  // what the args below point into
  const detail::aos_planes<T, 3> q_planes(q, n, stride, xyz);
  const auto input = detail::in("p", p_planes);
  const auto output = detail::out("q", q_planes);
  // The planes' own checks first (null, extents that leave the address space): past them the
  // cloud's extent below cannot overflow.
  detail::check_arguments<T>(function, {input}, {output});
  // Whole points are read and written (n * stride scalars each side), so their extent must fit
  // in the address space too, and q must be p or lie apart from it (planes that interleave, as
  // q = p + 1 does, pass the plane checks but would overwrite points not yet read).
  const auto a = reinterpret_cast<std::uintptr_t>(p), b = reinterpret_cast<std::uintptr_t>(q);
  std::uintptr_t scalars = 0, bytes = 0, a_end = 0, b_end = 0;
  if (__builtin_mul_overflow(n, stride, &scalars) || __builtin_mul_overflow(scalars, sizeof(T), &bytes) ||
      __builtin_add_overflow(a, bytes, &a_end) || __builtin_add_overflow(b, bytes, &b_end))
    throw error(std::string("rigidbatch::") + function + ": 'p' (" + std::to_string(n) + " structs of " +
                std::to_string(stride) + " scalars) runs past the end of the address space: its stride or size is "
                "too large");
  if (q != p && n > 0 && a < b_end && b < a_end)
    throw error(std::string("rigidbatch::") + function + ": 'q' overlaps 'p' without being it (" + std::to_string(n) +
                " points of " + std::to_string(stride) +
                " scalars: the scalars after x y z are copied, so q must be p or apart from it)");
  detail::checked_call<T>(function, entry, {input}, {output}, u, /*whole_structs=*/true);
}

}  // namespace

void so3_apply(const float (&R)[9], const float* p, float* q, std::size_t n, std::size_t stride) {
  run_on_cloud("so3_apply", &detail::kernel_table<float>::so3_apply_one, R, p, q, n, stride);
}
void so3_apply(const double (&R)[9], const double* p, double* q, std::size_t n, std::size_t stride) {
  run_on_cloud("so3_apply", &detail::kernel_table<double>::so3_apply_one, R, p, q, n, stride);
}
void se3_transform_points(const float (&g)[12], const float* p, float* q, std::size_t n, std::size_t stride) {
  run_on_cloud("se3_transform_points", &detail::kernel_table<float>::se3_transform_points_one, g, p, q, n, stride);
}
void se3_transform_points(const double (&g)[12], const double* p, double* q, std::size_t n, std::size_t stride) {
  run_on_cloud("se3_transform_points", &detail::kernel_table<double>::se3_transform_points_one, g, p, q, n, stride);
}

}  // namespace rigidbatch
