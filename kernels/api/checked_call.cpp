#include "api/checked_call.hpp"

#include <cstdint>
#include <string>

#include "driver/parallel.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch::detail {
namespace {

constexpr std::size_t max_planes = 64;

[[noreturn]] void fail(const char* function, const std::string& what) {
  throw rigidbatch::error(std::string("rigidbatch::") + function + ": " + what);
}

std::string quoted(const char* name) { return std::string("'") + name + "'"; }

std::string plane_name(const char* name, std::size_t k) {
  return "plane " + std::to_string(k) + " of " + quoted(name);
}

// [a, a + n) and [b, b + n) share a byte.
template <class T>
bool overlap(const T* a, const T* b, std::size_t n) {
  const auto x = reinterpret_cast<std::uintptr_t>(a), y = reinterpret_cast<std::uintptr_t>(b);
  const std::uintptr_t bytes = n * sizeof(T);
  return x < y + bytes && y < x + bytes;
}

}  // namespace

template <class T>
void check_arguments(const char* function, std::initializer_list<input_arg<T>> inputs,
                     std::initializer_list<output_arg<T>> outputs) {
  const char* first_name = inputs.size() ? inputs.begin()->name : outputs.begin()->name;
  const std::size_t n = inputs.size() ? inputs.begin()->size : outputs.begin()->size;
  auto check_size = [&](const char* name, std::size_t size) {
    if (size != n)
      fail(function, quoted(name) + " has " + std::to_string(size) + " elements but " +
                         quoted(first_name) + " has " + std::to_string(n));
  };
  for (const auto& a : inputs) check_size(a.name, a.size);
  for (const auto& a : outputs) check_size(a.name, a.size);
  if (n == 0) return;
  for (const auto& a : inputs)
    for (std::size_t k = 0; k < a.components; ++k)
      if (!a.planes[k]) fail(function, plane_name(a.name, k) + " is null (size " + std::to_string(n) + ")");
  for (const auto& a : outputs)
    for (std::size_t k = 0; k < a.components; ++k)
      if (!a.planes[k]) fail(function, plane_name(a.name, k) + " is null (size " + std::to_string(n) + ")");

  for (auto a = outputs.begin(); a != outputs.end(); ++a) {
    for (std::size_t k = 0; k < a->components; ++k) {
      for (auto b = a; b != outputs.end(); ++b)
        for (std::size_t j = (b == a ? k + 1 : 0); j < b->components; ++j)
          if (overlap(a->planes[k], b->planes[j], n))
            fail(function, "output " + plane_name(a->name, k) + " overlaps output " +
                               plane_name(b->name, j));
      for (const auto& i : inputs)
        for (std::size_t j = 0; j < i.components; ++j)
          if (a->planes[k] != i.planes[j] && overlap<T>(a->planes[k], i.planes[j], n))
            fail(function, "output " + plane_name(a->name, k) + " partly overlaps input " +
                               plane_name(i.name, j) + " (in-place use needs the very same plane)");
    }
  }
}

template <class T>
void checked_call(const char* function, kernel_fn<T> kernel_table<T>::*entry,
                  std::initializer_list<input_arg<T>> inputs,
                  std::initializer_list<output_arg<T>> outputs, const T* uniform) {
  check_arguments(function, inputs, outputs);
  const kernel_fn<T> fn = active_table<T>().*entry;
  const std::size_t n = inputs.size() ? inputs.begin()->size : outputs.begin()->size;
  if (n == 0) return;
  const T* in_planes[max_planes];
  T* out_planes[max_planes];
  std::size_t n_in = 0, n_out = 0;
  for (const auto& a : inputs)
    for (std::size_t k = 0; k < a.components; ++k) in_planes[n_in++] = a.planes[k];
  for (const auto& a : outputs)
    for (std::size_t k = 0; k < a.components; ++k) out_planes[n_out++] = a.planes[k];
  run_parallel(fn, in_planes, n_in, uniform, out_planes, n_out, n);
}

#define RB_INSTANTIATE(T)                                                                      \
  template void check_arguments<T>(const char*, std::initializer_list<input_arg<T>>,          \
                                   std::initializer_list<output_arg<T>>);                     \
  template void checked_call<T>(const char*, kernel_fn<T> kernel_table<T>::*,                 \
                                std::initializer_list<input_arg<T>>,                          \
                                std::initializer_list<output_arg<T>>, const T*);
RB_INSTANTIATE(float)
RB_INSTANTIATE(double)
#undef RB_INSTANTIATE

}  // namespace rigidbatch::detail
