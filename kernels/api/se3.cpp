// Public SE(3) and adjoint entry points: check, then call the active ISA's kernel.
#include "rigidbatch/adjoint.hpp"
#include "rigidbatch/se3.hpp"

#include "api/entry_points.hpp"

namespace rigidbatch {

RB_SOA_1_1(se3_exp, twist, xi, pose, g)
RB_SOA_1_1(se3_log, pose, g, twist, xi)
RB_SOA_2_1(se3_compose, pose, a, pose, b, pose, c)
RB_SOA_1_1(se3_inverse, pose, g, pose, ginv)
RB_SOA_2_1(se3_relative, pose, a, pose, b, pose, c)
RB_SOA_2_1(se3_transform_points, pose, g, vec3, p, vec3, q)
RB_UNIFORM_1_1(se3_transform_points, se3_transform_points_one, 12, g, vec3, p, vec3, q)
RB_SOA_1_1(se3_adjoint, pose, g, adjoint, A)
RB_SOA_2_1(se3_adjoint_apply, pose, g, twist, xi, twist, out)
RB_SOA_2_1(se3_adjoint_inverse_apply, pose, g, twist, xi, twist, out)
RB_SOA_2_1(se3_coadjoint_apply, pose, g, wrench, F, wrench, out)

// Per-pose t (an array of n scalars) or one t for the whole batch.
#define RB_INTERPOLATE(T)                                                                                 \
  void se3_interpolate(const_pose_view<T> a, const_pose_view<T> b, const T* t, pose_view<T> c) {          \
    const soa_view<const T, 1> tv({t}, a.size);                                                           \
    detail::checked_call<T>("se3_interpolate", &detail::kernel_table<T>::se3_interpolate,                 \
                            {detail::in("a", a), detail::in("b", b), detail::in("t", tv)}, {detail::out("c", c)}); \
  }                                                                                                       \
  void se3_interpolate(const_pose_view<T> a, const_pose_view<T> b, T t, pose_view<T> c) {                 \
    detail::checked_call<T>("se3_interpolate", &detail::kernel_table<T>::se3_interpolate_one,             \
                            {detail::in("a", a), detail::in("b", b)}, {detail::out("c", c)}, &t);         \
  }
RB_INTERPOLATE(float)
RB_INTERPOLATE(double)
#undef RB_INTERPOLATE

}  // namespace rigidbatch
