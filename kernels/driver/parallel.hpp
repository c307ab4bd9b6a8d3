#pragma once
// Splits a batch over OpenMP threads in fixed chunks (baseline code; kernels stay single-threaded).
#include <cstddef>

#include "dispatch/table.hpp"

namespace rigidbatch::detail {

// Elements per chunk: a multiple of every register width, so only the batch's last chunk has a
// tail, and large enough (≈ 0.4 MB for so3_exp in float) that scheduling costs nothing.
constexpr std::size_t parallel_chunk = 8192;
// Below this many elements a call stays on the calling thread.
constexpr std::size_t parallel_threshold = 4 * parallel_chunk;

// Threads a call of n elements will use.
int threads_for(std::size_t n);

// fn over the batch, in chunks on threads_for(n) threads. Every element is computed by the same
// register kernel whatever the chunking, so results do not depend on the thread count.
template <class T>
void run_parallel(kernel_fn<T> fn, const batch_args<T>& args, std::size_t n_in, std::size_t n_out,
                  std::size_t n);

}  // namespace rigidbatch::detail
