#include "driver/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch::detail {
namespace {
std::atomic<int> requested_threads{0};
}  // namespace

int threads_for(std::size_t n) {
  if (n < parallel_threshold) return 1;
  const int requested = requested_threads.load(std::memory_order_relaxed);
  const int t = requested > 0 ? requested : omp_get_max_threads();
  const std::size_t chunks = (n + parallel_chunk - 1) / parallel_chunk;
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(t, 1)), chunks));
}

template <class T>
void run_parallel(kernel_fn<T> fn, const batch_args<T>& args, std::size_t n_in, std::size_t n_out,
                  std::size_t n) {
  for_each_chunk(n, [&](std::size_t first, std::size_t count) {
    if (count == n) return fn(args, n);
    const T* in_c[max_planes];
    T* out_c[max_planes];
    for (std::size_t k = 0; k < n_in; ++k) in_c[k] = args.in[k] + first * (args.in_stride ? args.in_stride[k] : 1);
    for (std::size_t k = 0; k < n_out; ++k) out_c[k] = args.out[k] + first * (args.out_stride ? args.out_stride[k] : 1);
    // Chunks start at multiples of parallel_chunk elements, which keeps aligned planes aligned for
    // streaming stores; each thread fences its own before the region's closing barrier.
    const batch_args<T> chunk{in_c, args.in_stride, args.uniform, out_c, args.out_stride, args.stream,
                              args.whole_structs};
    fn(chunk, count);
  });
}

template void run_parallel<float>(kernel_fn<float>, const batch_args<float>&, std::size_t, std::size_t,
                                  std::size_t);
template void run_parallel<double>(kernel_fn<double>, const batch_args<double>&, std::size_t, std::size_t,
                                   std::size_t);

}  // namespace rigidbatch::detail

namespace rigidbatch {

void set_num_threads(int n) {
  if (n < 0) throw error("rigidbatch::set_num_threads: 'n' is " + std::to_string(n) + "; it must be >= 0");
  detail::requested_threads.store(n, std::memory_order_relaxed);
}

int num_threads() {
  const int requested = detail::requested_threads.load(std::memory_order_relaxed);
  return requested > 0 ? requested : omp_get_max_threads();
}

}  // namespace rigidbatch
