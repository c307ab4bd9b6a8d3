#include "api/checked_call.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "driver/parallel.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/tuning.hpp"

namespace rigidbatch::detail {
namespace {


[[noreturn]] void fail(const char* function, const std::string& what) {
  throw rigidbatch::error(std::string("rigidbatch::") + function + ": " + what);
}

std::string quoted(const char* name) { return std::string("'") + name + "'"; }

std::string plane_name(const char* name, std::size_t k) {
  return "plane " + std::to_string(k) + " of " + quoted(name);
}

// The highest address a user's memory can reach: 2^57 bytes on 64-bit targets (x86-64 with
// five-level paging has 56-bit user addresses; AArch64 52, RISC-V Sv57 56). A plane whose last
// byte lies beyond it is not memory the caller owns, whatever the arithmetic says.
constexpr std::uintptr_t address_space_end = [] {
  std::uintptr_t end = std::numeric_limits<std::uintptr_t>::max();
  if constexpr (sizeof(std::uintptr_t) >= 8) end = std::uintptr_t(1) << 57;
  return end;
}();

// The bytes a strided plane of n elements touches: n > 0 scalars from p, `stride` apart.
struct extent {
  std::uintptr_t first, last;  // byte addresses of the first and one past the last scalar
  std::size_t stride;          // in scalars
};

// The plane's extent, or false when it does not fit: (n - 1) * stride + 1 scalars whose byte
// count overflows, or which run past the end of the address space (a "negative" stride such as
// size_t(-1) is a huge one). Every product is checked, so an overlap test on the result cannot
// be fooled by a wrapped extent.
template <class T>
bool extent_of(const T* p, std::size_t stride, std::size_t n, extent& e) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::size_t scalars, bytes;
  if (__builtin_mul_overflow(n - 1, stride, &scalars) || __builtin_add_overflow(scalars, std::size_t(1), &scalars) ||
      __builtin_mul_overflow(scalars, sizeof(T), &bytes) ||
      bytes > std::size_t(std::numeric_limits<std::ptrdiff_t>::max()))
    return false;
  std::uintptr_t last;
  if (__builtin_add_overflow(a, bytes, &last) || last > address_space_end) return false;
  e = {a, last, stride};
  return true;
}

// Whether two planes have a byte in common.
template <class T>
bool share_memory(const extent& a, const extent& b) {
  if (!(a.first < b.last && b.first < a.last)) return false;
  // Same stride: the scalars of b sit at a fixed byte offset r (mod the struct size) from those
  // of a. They miss every scalar of a when that offset leaves a whole scalar's room on either
  // side: interleaved components of one array of structs. A start a byte or a few off (not a
  // whole number of scalars) straddles a scalar of a and does share memory.
  if (a.stride == b.stride && a.stride > 1) {
    const std::uintptr_t period = a.stride * sizeof(T);
    const std::uintptr_t r = (b.first >= a.first ? b.first - a.first : period - (a.first - b.first) % period) % period;
    if (r >= sizeof(T) && r <= period - sizeof(T)) return false;
  }
  return true;
}

}  // namespace

void check_stride(const char* function, std::size_t stride, std::size_t minimum) {
  if (stride < minimum)
    fail(function, "'stride' is " + std::to_string(stride) + " scalars; it must be at least " +
                       std::to_string(minimum));
}

template <class T>
void check_arguments(const char* function, arg_list<input_arg<T>> inputs,
                     arg_list<output_arg<T>> outputs) {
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
  // An argument with strides is one array of structs (aos_planes): it is named as the array, a
  // view by its plane.
  auto where = [&](const auto& a, std::size_t k) {
    if (!a.strides) return plane_name(a.name, k);
    return quoted(a.name) + " (" + std::to_string(n) + " structs of " + std::to_string(a.strides[k]) + " scalars)";
  };
  auto check_null = [&](const auto& a) {
    for (std::size_t k = 0; k < a.components; ++k)
      if (!a.planes[k])
        fail(function, (a.strides ? quoted(a.name) : plane_name(a.name, k)) + " is null (size " + std::to_string(n) + ")");
  };
  for (const auto& a : inputs) check_null(a);
  for (const auto& a : outputs) check_null(a);

  auto stride = [](const auto& a, std::size_t k) { return a.strides ? a.strides[k] : std::size_t(1); };
  // Every plane's extent, checked, before any overlap test reads them.
  auto checked_extent = [&](const auto& a, std::size_t k) {
    extent e;
    if (!extent_of(a.planes[k], stride(a, k), n, e))
      fail(function, where(a, k) + (a.strides ? "" : " (" + std::to_string(n) + " elements)") +
                         " runs past the end of the address space: its stride or size is too large (a "
                         "negative stride converted to size_t is a huge one)");
    return e;
  };
  for (const auto& a : inputs)
    for (std::size_t k = 0; k < a.components; ++k) checked_extent(a, k);
  for (auto a = outputs.begin(); a != outputs.end(); ++a) {
    for (std::size_t k = 0; k < a->components; ++k) {
      const extent ea = checked_extent(*a, k);
      for (auto b = a; b != outputs.end(); ++b)
        for (std::size_t j = (b == a ? k + 1 : 0); j < b->components; ++j)
          if (share_memory<T>(ea, checked_extent(*b, j)))
            fail(function, "output " + where(*a, k) + " overlaps output " + where(*b, j));
      for (const auto& i : inputs)
        for (std::size_t j = 0; j < i.components; ++j) {
          const bool same = a->planes[k] == i.planes[j] && stride(*a, k) == stride(i, j);
          if (!same && share_memory<T>(ea, checked_extent(i, j)))
            fail(function, "output " + where(*a, k) + " partly overlaps input " + where(i, j) +
                               " (in-place use needs the very same plane)");
        }
    }
  }
}

// The planes the arguments bring must be the planes the entry's operation has.
template <class T>
void check_shape(const char* function, const op_entry<T>& e, arg_list<input_arg<T>> inputs,
                 arg_list<output_arg<T>> outputs, const T* uniform) {
  std::size_t n_in = 0, n_out = 0;
  for (const auto& a : inputs) n_in += a.components;
  for (const auto& a : outputs) n_out += a.components;
  if (n_in != e.inputs || n_out != e.outputs || (uniform != nullptr) != (e.uniforms > 0) || !e.run)
    fail(function, "the call brings " + std::to_string(n_in) + " input and " + std::to_string(n_out) +
                       " output planes" + (uniform ? " and uniforms" : "") + ", but its operation has " +
                       std::to_string(e.inputs) + " and " + std::to_string(e.outputs) + " and " +
                       std::to_string(e.uniforms) + " uniforms (a bug in rigidbatch: its ops.def row and "
                       "entry point disagree)");
}

template <class T>
void checked_call(const char* function, op_entry<T> kernel_table<T>::*entry,
                  arg_list<input_arg<T>> inputs,
                  arg_list<output_arg<T>> outputs, const T* uniform, bool whole_structs) {
  const op_entry<T>& e = active_table<T>().*entry;
  check_shape(function, e, inputs, outputs, uniform);
  check_arguments<T>(function, inputs, outputs);
  const kernel_fn<T> fn = e.run;
  const std::size_t n = inputs.size() ? inputs.begin()->size : outputs.begin()->size;
  if (n == 0) return;
  const T* in_planes[max_planes];
  T* out_planes[max_planes];
  std::size_t in_strides[max_planes], out_strides[max_planes];
  std::size_t n_in = 0, n_out = 0;
  bool strided_in = false, strided_out = false;
  for (const auto& a : inputs)
    for (std::size_t k = 0; k < a.components; ++k, ++n_in) {
      in_planes[n_in] = a.planes[k];
      in_strides[n_in] = a.strides ? a.strides[k] : 1;
      strided_in |= in_strides[n_in] != 1;
    }
  for (const auto& a : outputs)
    for (std::size_t k = 0; k < a.components; ++k, ++n_out) {
      out_planes[n_out] = a.planes[k];
      out_strides[n_out] = a.strides ? a.strides[k] : 1;
      strided_out |= out_strides[n_out] != 1;
    }
  // Streaming stores pay off once the output is well beyond the caches: the lines they skip
  // reading would be evicted unused anyway.
  // Contiguous planes must all be 64-byte aligned. An array-of-structs output is left to the
  // driver, which streams from wherever its stores become register-aligned.
  bool stream = n * n_out * sizeof(T) >= tuning::streaming_threshold_bytes;
  for (std::size_t k = 0; k < n_out && stream && !strided_out; ++k)
    stream = reinterpret_cast<std::uintptr_t>(out_planes[k]) % 64 == 0;
  const batch_args<T> args{in_planes, strided_in ? in_strides : nullptr, uniform, out_planes,
                           strided_out ? out_strides : nullptr, stream, whole_structs};
  run_parallel(fn, args, n_in, n_out, n);
}

#define RB_INSTANTIATE(T)                                                                      \
  template void check_arguments<T>(const char*, arg_list<input_arg<T>>,          \
                                   arg_list<output_arg<T>>);                     \
  template void checked_call<T>(const char*, op_entry<T> kernel_table<T>::*,                 \
                                arg_list<input_arg<T>>,                          \
                                arg_list<output_arg<T>>, const T*, bool);
RB_INSTANTIATE(float)
RB_INSTANTIATE(double)
#undef RB_INSTANTIATE

}  // namespace rigidbatch::detail
