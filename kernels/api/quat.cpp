// Public quaternion entry points: check, then call the active ISA's kernel.
#include "rigidbatch/quat.hpp"

#include "api/entry_points.hpp"

namespace rigidbatch {

RB_SOA_2_1(quat_mul, quat, p, quat, q, quat, r)
RB_SOA_1_1(quat_conjugate, quat, q, quat, qc)
RB_SOA_1_1(quat_normalize, quat, q, quat, qn)
RB_SOA_2_1(quat_rotate, quat, q, vec3, p, vec3, out)
RB_UNIFORM_1_1(quat_rotate, quat_rotate_one, 4, q, vec3, p, vec3, out)
RB_SOA_1_1(quat_to_rot3, quat, q, rot3, R)
RB_SOA_1_1(rot3_to_quat, rot3, R, quat, q)
RB_SOA_1_1(quat_from_rotvec, vec3, phi, quat, q)
RB_SOA_1_1(quat_to_rotvec, quat, q, vec3, phi)

#define RB_SLERP(T)                                                                                       \
  void quat_slerp(const_quat_view<T> q0, const_quat_view<T> q1, const_scalar_view<T> t, quat_view<T> q) { \
    detail::checked_call<T>("quat_slerp", &detail::kernel_table<T>::quat_slerp,                           \
                            {detail::in("q0", q0), detail::in("q1", q1), detail::in("t", t)}, {detail::out("q", q)}); \
  }                                                                                                       \
  void quat_slerp(const_quat_view<T> q0, const_quat_view<T> q1, T t, quat_view<T> q) {                    \
    detail::checked_call<T>("quat_slerp", &detail::kernel_table<T>::quat_slerp_one_t,                     \
                            {detail::in("q0", q0), detail::in("q1", q1)}, {detail::out("q", q)}, &t);     \
  }
RB_SLERP(float)
RB_SLERP(double)
#undef RB_SLERP

}  // namespace rigidbatch
