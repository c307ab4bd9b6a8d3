// Public layout conversions: an array of structs seen as strided planes, copied through the
// staged driver.
#include "rigidbatch/layout.hpp"

#include "api/checked_call.hpp"

namespace rigidbatch {
namespace {
using detail::aos_planes;
using detail::checked_call;
using detail::in;
using detail::kernel_table;
using detail::out;

constexpr std::array<std::size_t, 3> xyz{0, 1, 2};
constexpr std::array<std::size_t, 9> row_major{0, 1, 2, 3, 4, 5, 6, 7, 8};
// rot3 plane k = (row r, column c) = k / 3, k % 3 sits at 3 c + r in a column-major matrix.
constexpr std::array<std::size_t, 9> column_major{0, 3, 6, 1, 4, 7, 2, 5, 8};

template <class T>
void from_interleaved(const T* xyz_in, std::size_t n, vec3_view<T> p, std::size_t stride) {
  detail::check_stride("vec3_from_interleaved", stride, 3);
  checked_call<T>("vec3_from_interleaved", &kernel_table<T>::copy3,
                  {in("xyz", aos_planes<const T, 3>(xyz_in, n, stride, xyz))}, {out("p", p)});
}
template <class T>
void to_interleaved(const_vec3_view<T> p, T* xyz_out, std::size_t stride) {
  detail::check_stride("vec3_to_interleaved", stride, 3);
  checked_call<T>("vec3_to_interleaved", &kernel_table<T>::copy3, {in("p", p)},
                  {out("xyz", aos_planes<T, 3>(xyz_out, p.size, stride, xyz))});
}
template <class T>
void from_matrices(const char* fn, const T* m, std::size_t n, rot3_view<T> R,
                   const std::array<std::size_t, 9>& order) {
  checked_call<T>(fn, &kernel_table<T>::copy9, {in("m", aos_planes<const T, 9>(m, n, 9, order))}, {out("R", R)});
}
template <class T>
void to_matrices(const char* fn, const_rot3_view<T> R, T* m, const std::array<std::size_t, 9>& order) {
  checked_call<T>(fn, &kernel_table<T>::copy9, {in("R", R)}, {out("m", aos_planes<T, 9>(m, R.size, 9, order))});
}
}  // namespace

void vec3_from_interleaved(const float* xyz, std::size_t n, vec3_view<float> p, std::size_t stride) { from_interleaved(xyz, n, p, stride); }
void vec3_from_interleaved(const double* xyz, std::size_t n, vec3_view<double> p, std::size_t stride) { from_interleaved(xyz, n, p, stride); }
void vec3_to_interleaved(const_vec3_view<float> p, float* xyz, std::size_t stride) { to_interleaved(p, xyz, stride); }
void vec3_to_interleaved(const_vec3_view<double> p, double* xyz, std::size_t stride) { to_interleaved(p, xyz, stride); }

void rot3_from_column_major(const float* m, std::size_t n, rot3_view<float> R) { from_matrices("rot3_from_column_major", m, n, R, column_major); }
void rot3_from_column_major(const double* m, std::size_t n, rot3_view<double> R) { from_matrices("rot3_from_column_major", m, n, R, column_major); }
void rot3_to_column_major(const_rot3_view<float> R, float* m) { to_matrices("rot3_to_column_major", R, m, column_major); }
void rot3_to_column_major(const_rot3_view<double> R, double* m) { to_matrices("rot3_to_column_major", R, m, column_major); }
void rot3_from_row_major(const float* m, std::size_t n, rot3_view<float> R) { from_matrices("rot3_from_row_major", m, n, R, row_major); }
void rot3_from_row_major(const double* m, std::size_t n, rot3_view<double> R) { from_matrices("rot3_from_row_major", m, n, R, row_major); }
void rot3_to_row_major(const_rot3_view<float> R, float* m) { to_matrices("rot3_to_row_major", R, m, row_major); }
void rot3_to_row_major(const_rot3_view<double> R, double* m) { to_matrices("rot3_to_row_major", R, m, row_major); }

}  // namespace rigidbatch
