// Public SO(3) entry points: check, then call the active ISA's kernel.
#include "rigidbatch/so3.hpp"

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {
using detail::checked_call;
using detail::in;
using detail::kernel_table;
using detail::out;

template <class T>
void exp_impl(const_vec3_view<T> phi, rot3_view<T> R) {
  checked_call<T>("so3_exp", &kernel_table<T>::so3_exp, {in("phi", phi)}, {out("R", R)});
}
template <class T>
void log_impl(const_rot3_view<T> R, vec3_view<T> phi) {
  checked_call<T>("so3_log", &kernel_table<T>::so3_log, {in("R", R)}, {out("phi", phi)});
}
template <class T>
void compose_impl(const_rot3_view<T> A, const_rot3_view<T> B, rot3_view<T> R) {
  checked_call<T>("so3_compose", &kernel_table<T>::so3_compose, {in("A", A), in("B", B)}, {out("R", R)});
}
template <class T>
void inverse_impl(const_rot3_view<T> R, rot3_view<T> Rinv) {
  checked_call<T>("so3_inverse", &kernel_table<T>::so3_inverse, {in("R", R)}, {out("Rinv", Rinv)});
}
template <class T>
void apply_impl(const_rot3_view<T> R, const_vec3_view<T> p, vec3_view<T> q) {
  checked_call<T>("so3_apply", &kernel_table<T>::so3_apply, {in("R", R), in("p", p)}, {out("q", q)});
}
template <class T>
void apply_one_impl(const T (&R)[9], const_vec3_view<T> p, vec3_view<T> q) {
  checked_call<T>("so3_apply", &kernel_table<T>::so3_apply_one, {in("p", p)}, {out("q", q)}, R);
}
template <class T>
void apply_one_aos_impl(const T (&R)[9], const T* p, T* q, std::size_t n, std::size_t stride) {
  detail::check_stride("so3_apply", stride, 3);
  constexpr std::array<std::size_t, 3> xyz{0, 1, 2};
  checked_call<T>("so3_apply", &kernel_table<T>::so3_apply_one,
                  {in("p", detail::aos_planes<const T, 3>(p, n, stride, xyz))},
                  {out("q", detail::aos_planes<T, 3>(q, n, stride, xyz))}, R);
}
}  // namespace

void so3_exp(const_vec3_view<float> phi, rot3_view<float> R) { exp_impl(phi, R); }
void so3_exp(const_vec3_view<double> phi, rot3_view<double> R) { exp_impl(phi, R); }
void so3_log(const_rot3_view<float> R, vec3_view<float> phi) { log_impl(R, phi); }
void so3_log(const_rot3_view<double> R, vec3_view<double> phi) { log_impl(R, phi); }
void so3_compose(const_rot3_view<float> A, const_rot3_view<float> B, rot3_view<float> R) { compose_impl(A, B, R); }
void so3_compose(const_rot3_view<double> A, const_rot3_view<double> B, rot3_view<double> R) { compose_impl(A, B, R); }
void so3_inverse(const_rot3_view<float> R, rot3_view<float> Rinv) { inverse_impl(R, Rinv); }
void so3_inverse(const_rot3_view<double> R, rot3_view<double> Rinv) { inverse_impl(R, Rinv); }
void so3_apply(const_rot3_view<float> R, const_vec3_view<float> p, vec3_view<float> q) { apply_impl(R, p, q); }
void so3_apply(const_rot3_view<double> R, const_vec3_view<double> p, vec3_view<double> q) { apply_impl(R, p, q); }
void so3_apply(const float (&R)[9], const_vec3_view<float> p, vec3_view<float> q) { apply_one_impl(R, p, q); }
void so3_apply(const double (&R)[9], const_vec3_view<double> p, vec3_view<double> q) { apply_one_impl(R, p, q); }
void so3_apply(const float (&R)[9], const float* p, float* q, std::size_t n, std::size_t stride) { apply_one_aos_impl(R, p, q, n, stride); }
void so3_apply(const double (&R)[9], const double* p, double* q, std::size_t n, std::size_t stride) { apply_one_aos_impl(R, p, q, n, stride); }

}  // namespace rigidbatch
