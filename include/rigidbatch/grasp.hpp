#pragma once
// Batched grasp maps (Murray, Li & Sastry, chapter 5): the net wrench on an object from the
// wrenches of k contacts (1 <= k <= 8),
//   F_o = sum_i Ad_{g_oc_i^-1}^T F_c_i = sum_i (R_i f_i, p_i x (R_i f_i) + R_i tau_i),
// with g_oc_i = (R_i, p_i) the pose of contact frame i in the object frame and F_c_i = (f_i, tau_i)
// the wrench contact i applies, in its own frame. For N grasps of the same k:
//   grasp_wrench(g_oc, F_c, F_o)     every grasp has its own contact poses: g_oc has 12 k planes
//                                    (contact_poses_<k>_batch<T>, contact i in planes 12 i ..
//                                    12 i + 11, the pose layout), F_c 6 k planes
//                                    (contact_wrenches_<k>_batch<T>, contact i in planes 6 i ..
//                                    6 i + 5), F_o a wrench batch;
//   grasp_wrench(g_oc[12 k], F_c, F_o) one set of contact poses for the whole batch (a fixed grasp
//                                    under varying contact forces), the same bits as the
//                                    per-element form with those poses.
// The contact poses are taken as given (R is not checked for orthonormality; any 3x3 R and p give
// sum_i (R_i f_i, p_i x R_i f_i + R_i tau_i)). Contacts are summed in order, so results do not
// depend on threads; one contact at the identity returns its wrench exactly.
//
// Argument checks, in-place use and NaN/Inf as in rigidbatch/se3.hpp (F_o may be the first six
// planes of F_c).
//
// Errors (max measured by the tests over random contact rotations, contact points with |p| up to
// 1e3 and wrenches with |f|, |tau| up to 10, plus identity poses; force relative to sum_i |f_i|,
// torque to sum_i (|p_i| |f_i| + |tau_i|)), float / double, for every k = 1..8 and both forms:
// 2.6e-7 / 6.4e-16. The tests bound them by k times 1e-6 / 2e-15.
#include <cstddef>

#include "rigidbatch/soa.hpp"

// The library's symbols are hidden but for what the public headers declare.
#pragma GCC visibility push(default)
namespace rigidbatch {

constexpr std::size_t max_grasp_contacts = 8;

#define RIGIDBATCH_GRASP_FUNCTIONS(k, T)                                                                 \
  void grasp_wrench(const_contact_poses_##k##_view<T> g_oc, const_contact_wrenches_##k##_view<T> F_c,   \
                    wrench_view<T> F_o);                                                                 \
  void grasp_wrench(const T (&g_oc)[12 * (k)], const_contact_wrenches_##k##_view<T> F_c, wrench_view<T> F_o);
#define RIGIDBATCH_GRASP_FUNCTIONS_BOTH(k) RIGIDBATCH_GRASP_FUNCTIONS(k, float) RIGIDBATCH_GRASP_FUNCTIONS(k, double)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(1)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(2)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(3)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(4)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(5)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(6)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(7)
RIGIDBATCH_GRASP_FUNCTIONS_BOTH(8)
#undef RIGIDBATCH_GRASP_FUNCTIONS_BOTH
#undef RIGIDBATCH_GRASP_FUNCTIONS

}  // namespace rigidbatch
#pragma GCC visibility pop
