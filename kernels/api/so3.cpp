// Public SO(3) entry points: check, then call the active ISA's kernel.
#include "rigidbatch/so3.hpp"

#include "api/entry_points.hpp"

namespace rigidbatch {

RB_SOA_1_1(so3_exp, vec3, phi, rot3, R)
RB_SOA_1_1(so3_log, rot3, R, vec3, phi)
RB_SOA_2_1(so3_compose, rot3, A, rot3, B, rot3, R)
RB_SOA_1_1(so3_inverse, rot3, R, rot3, Rinv)
RB_SOA_2_1(so3_apply, rot3, R, vec3, p, vec3, q)
RB_UNIFORM_1_1(so3_apply, so3_apply_one, 9, R, vec3, p, vec3, q)

void so3_apply(const float (&R)[9], const float* p, float* q, std::size_t n, std::size_t stride) {
  detail::run_on_cloud("so3_apply", &detail::kernel_table<float>::so3_apply_one, R, p, q, n, stride);
}
void so3_apply(const double (&R)[9], const double* p, double* q, std::size_t n, std::size_t stride) {
  detail::run_on_cloud("so3_apply", &detail::kernel_table<double>::so3_apply_one, R, p, q, n, stride);
}

}  // namespace rigidbatch
