// The STREAM-like triad a = b + s c, single-threaded: the machine's memory bandwidth measured in
// the same run as the kernels, so a kernel's bytes/s can be read as a share of it.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "support/harness.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

template <class T>
void triad(benchmark::State& state, std::size_t n) {
  current_fixture() = {};  // free whatever the previous row held
  std::vector<T> a(n, T(0)), b(n, T(1)), c(n, T(2));
  const T s = T(3);
  for (auto _ : state) {
    T* __restrict pa = a.data();
    const T* __restrict pb = b.data();
    const T* __restrict pc = c.data();
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
    benchmark::ClobberMemory();
  }
  if (a[n / 2] != T(7)) state.SkipWithError("triad computed a wrong value");
  const auto items = static_cast<std::int64_t>(state.iterations() * n);
  state.SetItemsProcessed(items);
  state.SetBytesProcessed(items * static_cast<std::int64_t>(3 * sizeof(T)));
}

}  // namespace

void register_stream_rows() {
  for (std::size_t n : batch_sizes()) {
    timed(benchmark::RegisterBenchmark(("triad/stream/-/f32/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& s) { triad<float>(s, n); }));
  }
}

}  // namespace rigidbatch::bench
