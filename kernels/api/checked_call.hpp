#pragma once
// Argument checks shared by every public entry point, then the call through the active table
// (baseline code). Nothing is written before every check has passed.
#include <cstddef>
#include <initializer_list>

#include "dispatch/active_table.hpp"
#include "rigidbatch/soa.hpp"

namespace rigidbatch::detail {

template <class T>
struct input_arg {
  const char* name;
  const T* const* planes;
  std::size_t components;
  std::size_t size;
};
template <class T>
struct output_arg {
  const char* name;
  T* const* planes;
  std::size_t components;
  std::size_t size;
};

template <class T, std::size_t K>
input_arg<T> in(const char* name, const soa_view<const T, K>& v) {
  return {name, v.plane.data(), K, v.size};
}
template <class T, std::size_t K>
output_arg<T> out(const char* name, const soa_view<T, K>& v) {
  return {name, v.plane.data(), K, v.size};
}

// Throws rigidbatch::error naming `function` and the argument when sizes differ, a plane is null
// with a nonzero size, two output planes overlap, or an output plane overlaps an input plane
// without being exactly it (exact aliasing is in-place use, which the driver supports).
template <class T>
void check_arguments(const char* function, std::initializer_list<input_arg<T>> inputs,
                     std::initializer_list<output_arg<T>> outputs);

// Checks, then runs `entry` of the active table over the batch, on threads if it is large.
template <class T>
void checked_call(const char* function, kernel_fn<T> kernel_table<T>::*entry,
                  std::initializer_list<input_arg<T>> inputs,
                  std::initializer_list<output_arg<T>> outputs, const T* uniform = nullptr);

}  // namespace rigidbatch::detail
