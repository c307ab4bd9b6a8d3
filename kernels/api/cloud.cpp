// Public entry points for array-of-structs point clouds under one pose.
#include "rigidbatch/cloud.hpp"

#include "api/entry_points.hpp"

namespace rigidbatch {

void se3_transform_points(const float (&g)[12], const float* p, float* q, std::size_t n, std::size_t stride) {
  detail::run_on_cloud("se3_transform_points", &detail::kernel_table<float>::se3_transform_points_one, g, p, q,
                       n, stride);
}
void se3_transform_points(const double (&g)[12], const double* p, double* q, std::size_t n, std::size_t stride) {
  detail::run_on_cloud("se3_transform_points", &detail::kernel_table<double>::se3_transform_points_one, g, p, q,
                       n, stride);
}

}  // namespace rigidbatch
