#pragma once
// Registers one operation's benchmark rows, all named <op>/<impl>/<arch>/<type>/<N>:
//   <op>/reference/-/<type>/<N>     the scalar reference over the batch
//   <op>/eigen/-/<type>/<N>         the plain Eigen loop a user would write (when given), built
//                                   with the default x86-64 flags like the rest of this program
//   <op>/traffic/<isa>/<type>/<N>   the operation's planes moved with no arithmetic, compiled for
//                                   each ISA, with plain or streaming stores (whichever is faster)
//   <op>/<peer>/<isa>/<type>/<N>    peers compiled for each ISA (bench/native/): `loop`, the plain
//                                   loop on the same planes; `eigen_native`, Eigen built for it
//   <op>/rigidbatch/<isa>/<type>/<N> the batch kernel on each ISA this CPU has
// at N = 1 Ki, 16 Ki and 4 Mi elements (or the op's own sizes), on random inputs. Every row
// checks its result against the reference's before it times anything, and reports items/s and
// bytes/s.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "native/peers.hpp"
#include "rigidbatch/soa.hpp"

namespace rigidbatch::bench {

template <class T> const char* type_name();
template <> inline const char* type_name<float>() { return "f32"; }
template <> inline const char* type_name<double>() { return "f64"; }

// How rows are timed: in ns, and by the wall clock when the kernels run on several threads
// (--threads=N), since CPU time would count only the benchmark's own thread. On one thread, CPU
// time: on a shared machine it leaves out the time the thread spent descheduled.
bool wall_clock_timing();
void set_wall_clock_timing(bool on);
// The --threads value the kernels run with (1 unless given; 0: every core).
int kernel_threads();
void set_kernel_threads(int n);
inline benchmark::internal::Benchmark* timed(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kNanosecond);
  if (wall_clock_timing()) b->UseRealTime();
  return b;
}

inline const std::vector<std::size_t>& batch_sizes() {
  static const std::vector<std::size_t> sizes = {1024, 16384, 4194304};
  return sizes;
}

// A peer's loop (Eigen, ...) over data of its own layout, prepared outside the timing.
template <class T, std::size_t KO>
struct peer_loop {
  std::function<void()> run;                       // one pass over the batch
  std::function<void(soa_batch<T, KO>&)> result;   // its last output, as SoA, for the check
};

// A peer compiled per ISA (bench/native/): its impl name, and how to run it on an op's input in
// the peer's own layout, prepared outside the timing like `eigen`.
template <class T, std::size_t KI, std::size_t KO>
struct native_peer {
  std::string impl;
  std::function<peer_loop<T, KO>(const soa_batch<T, KI>&, native::peer_fn<T>)> prepare;
};

// The `loop` peer of an operation on SoA planes: the same planes in and out, `u` shared.
template <class T, std::size_t KI, std::size_t KO>
native_peer<T, KI, KO> soa_loop(const T* u = nullptr) {
  return {"loop", [u](const soa_batch<T, KI>& in, native::peer_fn<T> run) {
            auto out = std::make_shared<soa_batch<T, KO>>(in.size());
            auto planes = std::make_shared<std::pair<std::vector<const T*>, std::vector<T*>>>();
            for (std::size_t k = 0; k < KI; ++k) planes->first.push_back(in.plane(k));
            for (std::size_t k = 0; k < KO; ++k) planes->second.push_back(out->plane(k));
            const std::size_t n = in.size();
            return peer_loop<T, KO>{[=] { run(planes->first.data(), u, planes->second.data(), n); },
                                    [out](soa_batch<T, KO>& o) { o = *out; }};
          }};
}

template <class T, std::size_t KI, std::size_t KO>
struct soa_op {
  using input = soa_batch<T, KI>;
  using output = soa_batch<T, KO>;
  std::string name;
  // The operation entry (rigidbatch::operations()) the rows time, when it is not `name`: the
  // layout rows time the copy entries, the cloud rows the one-pose transform.
  std::string entry;
  std::function<input(std::size_t n, std::uint64_t seed)> make_input;
  std::function<void(const input&, output&)> rigidbatch;
  std::function<void(const input&, output&)> reference;
  std::function<peer_loop<T, KO>(const input&)> eigen;  // may be empty
  // Instead of `rigidbatch`, for calls on data of another layout (an interleaved cloud, ...):
  // prepared once from the SoA input like a peer loop, then run on each ISA.
  std::function<peer_loop<T, KO>(const input&)> rigidbatch_prepared;
  // Peers compiled per ISA, where bench/native/peers_isa.cpp has them for this op's name.
  std::vector<native_peer<T, KI, KO>> native;
  // Memory traffic per element; defaults to (KI + KO) * sizeof(T).
  double bytes_per_element = 0;
  // Batch sizes of the rows (default batch_sizes()), and whether they include the traffic floors
  // (which depend on the planes only): ops that repeat another's shape and code path, or families
  // of many wide-output operations, keep their row count down this way (CI runs every row once).
  std::vector<std::size_t> sizes;
  bool floors = true;
  // Max |got - want| / max(1, |want|) the result check accepts. The test suite holds the real
  // accuracy bounds; this only catches a broken or mis-dispatched kernel.
  double tolerance = sizeof(T) == 4 ? 1e-4 : 1e-10;
};

// One fixture (inputs, reference output) alive at a time, shared by the rows of one op/type/N.
struct fixture_slot {
  std::string key;
  std::shared_ptr<void> data;
};
fixture_slot& current_fixture();

// Max |a - b| / max(1, |b|) over all entries; NaN counts as infinite.
template <class T, std::size_t K>
double max_relative_difference(const soa_batch<T, K>& a, const soa_batch<T, K>& b);

bool set_isa_or_skip(benchmark::State& state, const std::string& isa);

// The operation entries that have rigidbatch rows on every ISA, float and double; register_op
// adds its own, rows registered by hand call covers(). `rigidbatch_bench --check_coverage` fails
// for every operation of rigidbatch::operations() missing from it.
void covers(const std::string& entry, const char* type);
int check_coverage();

template <class T, std::size_t KI, std::size_t KO>
void register_op(const soa_op<T, KI, KO>& op);

}  // namespace rigidbatch::bench

#include "support/harness_impl.hpp"
