// Public entry points for array-of-structs point clouds: strided planes into the SoA kernels.
#include "rigidbatch/cloud.hpp"

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {

constexpr std::array<std::size_t, 3> xyz{0, 1, 2};

template <class T>
void transform_cloud(const T (&g)[12], const T* p, T* q, std::size_t n, std::size_t stride) {
  detail::check_stride("se3_transform_points", stride, 3);
  detail::checked_call<T>("se3_transform_points", &detail::kernel_table<T>::se3_transform_points_one,
                          {detail::in("p", detail::aos_planes<const T, 3>(p, n, stride, xyz))},
                          {detail::out("q", detail::aos_planes<T, 3>(q, n, stride, xyz))}, g);
}

}  // namespace

void se3_transform_points(const float (&g)[12], const float* p, float* q, std::size_t n, std::size_t stride) {
  transform_cloud(g, p, q, n, stride);
}
void se3_transform_points(const double (&g)[12], const double* p, double* q, std::size_t n, std::size_t stride) {
  transform_cloud(g, p, q, n, stride);
}

}  // namespace rigidbatch
