// Public quaternion entry points: check, then call the active ISA's kernel.
#include "rigidbatch/quat.hpp"

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {
using detail::checked_call;
using detail::in;
using detail::kernel_table;
using detail::out;

template <class T>
void mul_impl(const_quat_view<T> p, const_quat_view<T> q, quat_view<T> r) {
  checked_call<T>("quat_mul", &kernel_table<T>::quat_mul, {in("p", p), in("q", q)}, {out("r", r)});
}
template <class T>
void conjugate_impl(const_quat_view<T> q, quat_view<T> qc) {
  checked_call<T>("quat_conjugate", &kernel_table<T>::quat_conjugate, {in("q", q)}, {out("qc", qc)});
}
template <class T>
void normalize_impl(const_quat_view<T> q, quat_view<T> qn) {
  checked_call<T>("quat_normalize", &kernel_table<T>::quat_normalize, {in("q", q)}, {out("qn", qn)});
}
template <class T>
void rotate_impl(const_quat_view<T> q, const_vec3_view<T> p, vec3_view<T> o) {
  checked_call<T>("quat_rotate", &kernel_table<T>::quat_rotate, {in("q", q), in("p", p)}, {out("out", o)});
}
template <class T>
void rotate_one_impl(const T (&q)[4], const_vec3_view<T> p, vec3_view<T> o) {
  checked_call<T>("quat_rotate", &kernel_table<T>::quat_rotate_one, {in("p", p)}, {out("out", o)}, q);
}
template <class T>
void to_rot3_impl(const_quat_view<T> q, rot3_view<T> R) {
  checked_call<T>("quat_to_rot3", &kernel_table<T>::quat_to_rot3, {in("q", q)}, {out("R", R)});
}
template <class T>
void rot3_to_quat_impl(const_rot3_view<T> R, quat_view<T> q) {
  checked_call<T>("rot3_to_quat", &kernel_table<T>::rot3_to_quat, {in("R", R)}, {out("q", q)});
}
template <class T>
void from_rotvec_impl(const_vec3_view<T> phi, quat_view<T> q) {
  checked_call<T>("quat_from_rotvec", &kernel_table<T>::quat_from_rotvec, {in("phi", phi)}, {out("q", q)});
}
template <class T>
void to_rotvec_impl(const_quat_view<T> q, vec3_view<T> phi) {
  checked_call<T>("quat_to_rotvec", &kernel_table<T>::quat_to_rotvec, {in("q", q)}, {out("phi", phi)});
}
template <class T>
void slerp_impl(const_quat_view<T> q0, const_quat_view<T> q1, const_scalar_view<T> t, quat_view<T> q) {
  checked_call<T>("quat_slerp", &kernel_table<T>::quat_slerp, {in("q0", q0), in("q1", q1), in("t", t)},
                  {out("q", q)});
}
template <class T>
void slerp_one_t_impl(const_quat_view<T> q0, const_quat_view<T> q1, T t, quat_view<T> q) {
  checked_call<T>("quat_slerp", &kernel_table<T>::quat_slerp_one_t, {in("q0", q0), in("q1", q1)},
                  {out("q", q)}, &t);
}
}  // namespace

#define RB_QUAT_API(T)                                                                                     \
  void quat_mul(const_quat_view<T> p, const_quat_view<T> q, quat_view<T> r) { mul_impl(p, q, r); }         \
  void quat_conjugate(const_quat_view<T> q, quat_view<T> qc) { conjugate_impl(q, qc); }                  \
  void quat_normalize(const_quat_view<T> q, quat_view<T> qn) { normalize_impl(q, qn); }                  \
  void quat_rotate(const_quat_view<T> q, const_vec3_view<T> p, vec3_view<T> o) { rotate_impl(q, p, o); } \
  void quat_rotate(const T (&q)[4], const_vec3_view<T> p, vec3_view<T> o) { rotate_one_impl(q, p, o); }  \
  void quat_to_rot3(const_quat_view<T> q, rot3_view<T> R) { to_rot3_impl(q, R); }                        \
  void rot3_to_quat(const_rot3_view<T> R, quat_view<T> q) { rot3_to_quat_impl(R, q); }                   \
  void quat_from_rotvec(const_vec3_view<T> phi, quat_view<T> q) { from_rotvec_impl(phi, q); }            \
  void quat_to_rotvec(const_quat_view<T> q, vec3_view<T> phi) { to_rotvec_impl(q, phi); }                \
  void quat_slerp(const_quat_view<T> q0, const_quat_view<T> q1, const_scalar_view<T> t, quat_view<T> q) { \
    slerp_impl(q0, q1, t, q);                                                                            \
  }                                                                                                      \
  void quat_slerp(const_quat_view<T> q0, const_quat_view<T> q1, T t, quat_view<T> q) {                   \
    slerp_one_t_impl(q0, q1, t, q);                                                                      \
  }
RB_QUAT_API(float)
RB_QUAT_API(double)
#undef RB_QUAT_API

}  // namespace rigidbatch
