// Public Euler-angle entry points: check, then call the active ISA's kernel.
#include "rigidbatch/euler.hpp"

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {
using detail::checked_call;
using detail::in;
using detail::kernel_fn;
using detail::kernel_table;
using detail::out;

template <class T, std::size_t KI, std::size_t KO>
void convert(const char* name, kernel_fn<T> kernel_table<T>::*entry, const char* in_name,
             soa_view<const T, KI> x, const char* out_name, soa_view<T, KO> y) {
  checked_call<T>(name, entry, {in(in_name, x)}, {out(out_name, y)});
}
}  // namespace

#define RB_EULER_API(T, seq)                                                                   \
  void euler_##seq##_to_rot3(const_vec3_view<T> angles, rot3_view<T> R) {                      \
    convert<T>("euler_" #seq "_to_rot3", &kernel_table<T>::euler_##seq##_to_rot3, "angles", angles, "R", R); \
  }                                                                                            \
  void rot3_to_euler_##seq(const_rot3_view<T> R, vec3_view<T> angles) {                        \
    convert<T>("rot3_to_euler_" #seq, &kernel_table<T>::rot3_to_euler_##seq, "R", R, "angles", angles); \
  }                                                                                            \
  void euler_##seq##_to_quat(const_vec3_view<T> angles, quat_view<T> q) {                      \
    convert<T>("euler_" #seq "_to_quat", &kernel_table<T>::euler_##seq##_to_quat, "angles", angles, "q", q); \
  }                                                                                            \
  void quat_to_euler_##seq(const_quat_view<T> q, vec3_view<T> angles) {                       \
    convert<T>("quat_to_euler_" #seq, &kernel_table<T>::quat_to_euler_##seq, "q", q, "angles", angles); \
  }
RB_EULER_API(float, xyz)
RB_EULER_API(double, xyz)
RB_EULER_API(float, zyx)
RB_EULER_API(double, zyx)
#undef RB_EULER_API

}  // namespace rigidbatch
