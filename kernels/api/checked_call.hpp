#pragma once
// Argument checks shared by every public entry point, then the call through the active table
// (baseline code). Nothing is written before every check has passed.
#include <array>
#include <cstddef>
#include <initializer_list>

#include "dispatch/active_table.hpp"
#include "rigidbatch/soa.hpp"

namespace rigidbatch::detail {

// One argument: `components` planes of `size` elements; element i of plane k is at
// planes[k][i * strides[k]] (strides null: every plane contiguous).
template <class T>
struct input_arg {
  const char* name;
  const T* const* planes;
  const std::size_t* strides;
  std::size_t components;
  std::size_t size;
};
template <class T>
struct output_arg {
  const char* name;
  T* const* planes;
  const std::size_t* strides;
  std::size_t components;
  std::size_t size;
};

// An array of structs seen as K strided planes: n structs of `stride` scalars each, component k at
// scalar offset offsets[k] within a struct (interleaved xyz: stride 3, offsets 0 1 2).
template <class T, std::size_t K>
struct aos_planes {
  std::array<T*, K> plane{};
  std::array<std::size_t, K> stride{};
  std::size_t size = 0;
  aos_planes(T* base, std::size_t n, std::size_t stride_scalars, const std::array<std::size_t, K>& offsets)
      : size(n) {
    for (std::size_t k = 0; k < K; ++k) {
      plane[k] = base ? base + offsets[k] : nullptr;
      stride[k] = stride_scalars;
    }
  }
};

template <class T, std::size_t K>
input_arg<T> in(const char* name, const soa_view<const T, K>& v) {
  return {name, v.plane.data(), nullptr, K, v.size};
}
template <class T, std::size_t K>
output_arg<T> out(const char* name, const soa_view<T, K>& v) {
  return {name, v.plane.data(), nullptr, K, v.size};
}
template <class T, std::size_t K>
input_arg<T> in(const char* name, const aos_planes<const T, K>& a) {
  return {name, a.plane.data(), a.stride.data(), K, a.size};
}
template <class T, std::size_t K>
output_arg<T> out(const char* name, const aos_planes<T, K>& a) {
  return {name, a.plane.data(), a.stride.data(), K, a.size};
}

// Throws rigidbatch::error naming `function` and the argument when sizes differ, a plane is null
// with a nonzero size, two output planes share memory, or an output plane shares memory with an
// input plane without being exactly it (same start and stride: in-place use, which the driver
// supports). Strided planes that interleave (same stride, different offsets) do not share memory.
template <class T>
void check_arguments(const char* function, std::initializer_list<input_arg<T>> inputs,
                     std::initializer_list<output_arg<T>> outputs);

// Checks, then runs `entry` of the active table over the batch, on threads if it is large.
template <class T>
void checked_call(const char* function, kernel_fn<T> kernel_table<T>::*entry,
                  std::initializer_list<input_arg<T>> inputs,
                  std::initializer_list<output_arg<T>> outputs, const T* uniform = nullptr);

// Throws rigidbatch::error unless stride >= minimum ("rigidbatch::<function>: 'stride' is ...").
void check_stride(const char* function, std::size_t stride, std::size_t minimum);

}  // namespace rigidbatch::detail
