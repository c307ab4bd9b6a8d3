// Public SE(3) and adjoint entry points: check, then call the active ISA's kernel.
#include "rigidbatch/adjoint.hpp"
#include "rigidbatch/se3.hpp"

#include <array>

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {
using detail::checked_call;
using detail::in;
using detail::kernel_table;
using detail::out;

template <class T>
void exp_impl(const_twist_view<T> xi, pose_view<T> g) {
  checked_call<T>("se3_exp", &kernel_table<T>::se3_exp, {in("xi", xi)}, {out("g", g)});
}
template <class T>
void log_impl(const_pose_view<T> g, twist_view<T> xi) {
  checked_call<T>("se3_log", &kernel_table<T>::se3_log, {in("g", g)}, {out("xi", xi)});
}
template <class T>
void compose_impl(const_pose_view<T> a, const_pose_view<T> b, pose_view<T> c) {
  checked_call<T>("se3_compose", &kernel_table<T>::se3_compose, {in("a", a), in("b", b)}, {out("c", c)});
}
template <class T>
void inverse_impl(const_pose_view<T> g, pose_view<T> ginv) {
  checked_call<T>("se3_inverse", &kernel_table<T>::se3_inverse, {in("g", g)}, {out("ginv", ginv)});
}
template <class T>
void relative_impl(const_pose_view<T> a, const_pose_view<T> b, pose_view<T> c) {
  checked_call<T>("se3_relative", &kernel_table<T>::se3_relative, {in("a", a), in("b", b)}, {out("c", c)});
}
template <class T>
void interpolate_impl(const_pose_view<T> a, const_pose_view<T> b, const T* t, pose_view<T> c) {
  const soa_view<const T, 1> tv({t}, a.size);
  checked_call<T>("se3_interpolate", &kernel_table<T>::se3_interpolate, {in("a", a), in("b", b), in("t", tv)},
                  {out("c", c)});
}
template <class T>
void interpolate_one_impl(const_pose_view<T> a, const_pose_view<T> b, T t, pose_view<T> c) {
  checked_call<T>("se3_interpolate", &kernel_table<T>::se3_interpolate_one, {in("a", a), in("b", b)},
                  {out("c", c)}, &t);
}
template <class T>
void transform_impl(const_pose_view<T> g, const_vec3_view<T> p, vec3_view<T> q) {
  checked_call<T>("se3_transform_points", &kernel_table<T>::se3_transform_points, {in("g", g), in("p", p)},
                  {out("q", q)});
}
template <class T>
void transform_one_impl(const T (&g)[12], const_vec3_view<T> p, vec3_view<T> q) {
  checked_call<T>("se3_transform_points", &kernel_table<T>::se3_transform_points_one, {in("p", p)},
                  {out("q", q)}, g);
}
template <class T>
void adjoint_impl(const_pose_view<T> g, adjoint_view<T> A) {
  checked_call<T>("se3_adjoint", &kernel_table<T>::se3_adjoint, {in("g", g)}, {out("A", A)});
}
template <class T>
void adjoint_apply_impl(const_pose_view<T> g, const_twist_view<T> xi, twist_view<T> o) {
  checked_call<T>("se3_adjoint_apply", &kernel_table<T>::se3_adjoint_apply, {in("g", g), in("xi", xi)},
                  {out("out", o)});
}
template <class T>
void adjoint_inverse_apply_impl(const_pose_view<T> g, const_twist_view<T> xi, twist_view<T> o) {
  checked_call<T>("se3_adjoint_inverse_apply", &kernel_table<T>::se3_adjoint_inverse_apply,
                  {in("g", g), in("xi", xi)}, {out("out", o)});
}
template <class T>
void coadjoint_apply_impl(const_pose_view<T> g, const_wrench_view<T> F, wrench_view<T> o) {
  checked_call<T>("se3_coadjoint_apply", &kernel_table<T>::se3_coadjoint_apply, {in("g", g), in("F", F)},
                  {out("out", o)});
}
}  // namespace

void se3_exp(const_twist_view<float> xi, pose_view<float> g) { exp_impl(xi, g); }
void se3_exp(const_twist_view<double> xi, pose_view<double> g) { exp_impl(xi, g); }
void se3_log(const_pose_view<float> g, twist_view<float> xi) { log_impl(g, xi); }
void se3_log(const_pose_view<double> g, twist_view<double> xi) { log_impl(g, xi); }
void se3_compose(const_pose_view<float> a, const_pose_view<float> b, pose_view<float> c) { compose_impl(a, b, c); }
void se3_compose(const_pose_view<double> a, const_pose_view<double> b, pose_view<double> c) { compose_impl(a, b, c); }
void se3_inverse(const_pose_view<float> g, pose_view<float> ginv) { inverse_impl(g, ginv); }
void se3_inverse(const_pose_view<double> g, pose_view<double> ginv) { inverse_impl(g, ginv); }
void se3_relative(const_pose_view<float> a, const_pose_view<float> b, pose_view<float> c) { relative_impl(a, b, c); }
void se3_relative(const_pose_view<double> a, const_pose_view<double> b, pose_view<double> c) {
  relative_impl(a, b, c);
}
void se3_interpolate(const_pose_view<float> a, const_pose_view<float> b, const float* t, pose_view<float> c) {
  interpolate_impl(a, b, t, c);
}
void se3_interpolate(const_pose_view<double> a, const_pose_view<double> b, const double* t, pose_view<double> c) {
  interpolate_impl(a, b, t, c);
}
void se3_interpolate(const_pose_view<float> a, const_pose_view<float> b, float t, pose_view<float> c) {
  interpolate_one_impl(a, b, t, c);
}
void se3_interpolate(const_pose_view<double> a, const_pose_view<double> b, double t, pose_view<double> c) {
  interpolate_one_impl(a, b, t, c);
}
void se3_transform_points(const_pose_view<float> g, const_vec3_view<float> p, vec3_view<float> q) {
  transform_impl(g, p, q);
}
void se3_transform_points(const_pose_view<double> g, const_vec3_view<double> p, vec3_view<double> q) {
  transform_impl(g, p, q);
}
void se3_transform_points(const float (&g)[12], const_vec3_view<float> p, vec3_view<float> q) {
  transform_one_impl(g, p, q);
}
void se3_transform_points(const double (&g)[12], const_vec3_view<double> p, vec3_view<double> q) {
  transform_one_impl(g, p, q);
}
void se3_adjoint(const_pose_view<float> g, adjoint_view<float> A) { adjoint_impl(g, A); }
void se3_adjoint(const_pose_view<double> g, adjoint_view<double> A) { adjoint_impl(g, A); }
void se3_adjoint_apply(const_pose_view<float> g, const_twist_view<float> xi, twist_view<float> o) {
  adjoint_apply_impl(g, xi, o);
}
void se3_adjoint_apply(const_pose_view<double> g, const_twist_view<double> xi, twist_view<double> o) {
  adjoint_apply_impl(g, xi, o);
}
void se3_adjoint_inverse_apply(const_pose_view<float> g, const_twist_view<float> xi, twist_view<float> o) {
  adjoint_inverse_apply_impl(g, xi, o);
}
void se3_adjoint_inverse_apply(const_pose_view<double> g, const_twist_view<double> xi, twist_view<double> o) {
  adjoint_inverse_apply_impl(g, xi, o);
}
void se3_coadjoint_apply(const_pose_view<float> g, const_wrench_view<float> F, wrench_view<float> o) {
  coadjoint_apply_impl(g, F, o);
}
void se3_coadjoint_apply(const_pose_view<double> g, const_wrench_view<double> F, wrench_view<double> o) {
  coadjoint_apply_impl(g, F, o);
}

}  // namespace rigidbatch
