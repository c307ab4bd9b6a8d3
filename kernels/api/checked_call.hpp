#pragma once
// Argument checks shared by every public entry point, then the call through the active table
// (baseline code). Nothing is written before every check has passed.
#include <array>
#include <cstddef>
#include <initializer_list>
#include <type_traits>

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

// The arguments of one side of a call, from a braced list at a call site or an array built at
// run time (run_strided).
template <class A>
struct arg_list {
  arg_list(const A* p, std::size_t n) : first(p), count(n) {}
  const A* begin() const { return first; }
  const A* end() const { return first + count; }
  std::size_t size() const { return count; }
  const A* first;
  std::size_t count;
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
void check_arguments(const char* function, arg_list<input_arg<T>> inputs,
                     arg_list<output_arg<T>> outputs);
template <class T>
void check_arguments(const char* function, std::initializer_list<input_arg<T>> inputs,
                     std::initializer_list<output_arg<T>> outputs) {
  check_arguments<T>(function, {inputs.begin(), inputs.size()}, {outputs.begin(), outputs.size()});
}

// Checks, then runs `entry` of the active table over the batch, on threads if it is large. The
// arguments' planes must add up to the entry's shape (its ops.def row), and uniform must be
// given exactly when the entry has uniforms: a mismatch is a bug in the caller, reported as a
// rigidbatch::error before anything runs. whole_structs: see batch_args (point clouds only).
template <class T>
void checked_call(const char* function, op_entry<T> kernel_table<T>::*entry,
                  arg_list<input_arg<T>> inputs,
                  arg_list<output_arg<T>> outputs, const T* uniform = nullptr, bool whole_structs = false);
template <class T>
void checked_call(const char* function, op_entry<T> kernel_table<T>::*entry,
                  std::initializer_list<input_arg<T>> inputs,
                  std::initializer_list<output_arg<T>> outputs, const T* uniform = nullptr,
                  bool whole_structs = false) {
  checked_call<T>(function, entry, {inputs.begin(), inputs.size()}, {outputs.begin(), outputs.size()}, uniform,
                  whole_structs);
}

// A row's uniform argument: an array of N scalars, or one scalar by value.
template <class T, std::size_t N>
using uniform_param = std::conditional_t<N == 1, T, const T (&)[N]>;
template <class T, std::size_t N>
const T* uniform_data(const T (&u)[N]) { return u; }
template <class T>
const T* uniform_data(const T& u) { return &u; }
// The first of the uniform pointers a generated entry point lists (null when it lists none).
template <class T, class... Rest>
const T* first_uniform(const T* u, Rest...) { return u; }
template <class T>
const T* first_uniform(std::nullptr_t) { return nullptr; }

// Throws rigidbatch::error unless stride >= minimum ("rigidbatch::<function>: 'stride' is ...").
void check_stride(const char* function, std::size_t stride, std::size_t minimum);

}  // namespace rigidbatch::detail
