#pragma once
// Template definitions for harness.hpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "rigidbatch/dispatch.hpp"
#include "support/traffic.hpp"

namespace rigidbatch::bench {

template <class T, std::size_t K>
double max_relative_difference(const soa_batch<T, K>& a, const soa_batch<T, K>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double want = b(i, k);
      const double d = std::fabs(double(a(i, k)) - want) / std::max(1.0, std::fabs(want));
      if (!(d <= worst)) worst = std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
    }
  return worst;
}

namespace detail {

template <class T, std::size_t KI, std::size_t KO>
struct op_fixture {
  soa_batch<T, KI> in;
  soa_batch<T, KO> want;
  soa_batch<T, KO> out;
  std::unique_ptr<peer_loop<T, KO>> eigen;
  std::unique_ptr<peer_loop<T, KO>> prepared;  // rigidbatch on another layout
  std::map<std::string, std::unique_ptr<peer_loop<T, KO>>> natives;  // by "<impl>/<isa>"
};

template <class T, std::size_t KI, std::size_t KO>
op_fixture<T, KI, KO>& fixture_for(const soa_op<T, KI, KO>& op, std::size_t n) {
  const std::string key = op.name + "/" + type_name<T>() + "/" + std::to_string(n);
  fixture_slot& slot = current_fixture();
  if (slot.key != key) {
    slot.data.reset();  // free the previous fixture before building this one
    auto f = std::make_shared<op_fixture<T, KI, KO>>();
    f->in = op.make_input(n, 12345);
    f->want = soa_batch<T, KO>(n);
    f->out = soa_batch<T, KO>(n);
    op.reference(f->in, f->want);
    slot.data = f;
    slot.key = key;
  }
  return *static_cast<op_fixture<T, KI, KO>*>(slot.data.get());
}

inline void set_counters(benchmark::State& state, std::size_t n, double bytes_per_element) {
  const auto items = static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n);
  state.SetItemsProcessed(items);
  state.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(items) * bytes_per_element));
}

// How far a move's output is from what it must hold (0: exactly), at a few elements: every input
// plane added in order, plus the output plane's index.
template <class T, std::size_t KI, std::size_t KO>
double moved_planes_error(const soa_batch<T, KI>& in, const soa_batch<T, KO>& out) {
  double worst = 0;
  for (std::size_t i : {std::size_t(0), in.size() / 2, in.size() - 1}) {
    T sum = T(0);
    for (std::size_t k = 0; k < KI; ++k) sum += in(i, k);
    for (std::size_t k = 0; k < KO; ++k) worst = std::max(worst, std::fabs(double(out(i, k)) - double(sum + T(k))));
  }
  return worst;
}

inline bool check_or_skip(benchmark::State& state, double diff, double tolerance) {
  if (diff <= tolerance) return true;
  state.SkipWithError(("result differs from the reference by " + std::to_string(diff)).c_str());
  return false;
}

}  // namespace detail

template <class T, std::size_t KI, std::size_t KO>
void register_op(const soa_op<T, KI, KO>& op) {
  const double bytes = op.bytes_per_element > 0 ? op.bytes_per_element : double((KI + KO) * sizeof(T));
  covers(op.entry.empty() ? op.name : op.entry, type_name<T>());
  for (std::size_t n : op.sizes.empty() ? batch_sizes() : op.sizes) {
    const std::string tail = std::string("/") + type_name<T>() + "/" + std::to_string(n);
    timed(benchmark::RegisterBenchmark((op.name + "/reference/-" + tail).c_str(), [op, n, bytes](benchmark::State& state) {
      auto& f = detail::fixture_for(op, n);
      for (auto _ : state) {
        op.reference(f.in, f.out);
        benchmark::ClobberMemory();
      }
      detail::set_counters(state, n, bytes);
    }));
    if (op.eigen) {
      timed(benchmark::RegisterBenchmark((op.name + "/eigen/-" + tail).c_str(), [op, n, bytes](benchmark::State& state) {
        auto& f = detail::fixture_for(op, n);
        if (!f.eigen) f.eigen = std::make_unique<peer_loop<T, KO>>(op.eigen(f.in));
        f.eigen->run();
        f.eigen->result(f.out);
        if (!detail::check_or_skip(state, max_relative_difference(f.out, f.want), op.tolerance)) return;
        for (auto _ : state) {
          f.eigen->run();
          benchmark::ClobberMemory();
        }
        detail::set_counters(state, n, bytes);
      }));
    }
    for (const std::string& isa : compiled_isas()) {
      // Data not in SoA planes has no plane traffic to compare with.
      if (op.rigidbatch_prepared || !op.floors) break;
      // The floor: the same planes moved with no arithmetic (support/traffic.hpp).
      timed(benchmark::RegisterBenchmark((op.name + "/traffic/" + isa + tail).c_str(),
                                         [op, n, bytes, isa](benchmark::State& state) {
        if (!set_isa_or_skip(state, isa)) return;
        auto& f = detail::fixture_for(op, n);
        const T* in[KI];
        T* out[KO];
        for (std::size_t k = 0; k < KI; ++k) in[k] = f.in.plane(k);
        for (std::size_t k = 0; k < KO; ++k) out[k] = f.out.plane(k);
        const planes_mover<T> move(isa, in, KI, out, KO, n);
        move();
        if (!detail::check_or_skip(state, detail::moved_planes_error(f.in, f.out), 0)) return;
        for (auto _ : state) {
          move();
          benchmark::ClobberMemory();
        }
        state.counters["way"] = static_cast<double>(move.way());
        detail::set_counters(state, n, bytes);
      }));
    }
    for (const auto& peer : op.native) {
      for (const std::string& isa : compiled_isas()) {
        const native::peer_fn<T> run = native::find_peer<T>(isa, op.name, peer.impl);
        if (!run) continue;
        timed(benchmark::RegisterBenchmark((op.name + "/" + peer.impl + "/" + isa + tail).c_str(),
                                           [op, n, bytes, isa, peer, run](benchmark::State& state) {
          if (!set_isa_or_skip(state, isa)) return;
          auto& f = detail::fixture_for(op, n);
          auto& p = f.natives[peer.impl + "/" + isa];
          if (!p) p = std::make_unique<peer_loop<T, KO>>(peer.prepare(f.in, run));
          p->run();
          p->result(f.out);
          if (!detail::check_or_skip(state, max_relative_difference(f.out, f.want), op.tolerance)) return;
          for (auto _ : state) {
            p->run();
            benchmark::ClobberMemory();
          }
          detail::set_counters(state, n, bytes);
        }));
      }
    }
    for (const std::string& isa : compiled_isas()) {
      timed(benchmark::RegisterBenchmark((op.name + "/rigidbatch/" + isa + tail).c_str(),
                                   [op, n, bytes, isa](benchmark::State& state) {
        if (!set_isa_or_skip(state, isa)) return;
        auto& f = detail::fixture_for(op, n);
        if (op.rigidbatch_prepared) {
          if (!f.prepared) f.prepared = std::make_unique<peer_loop<T, KO>>(op.rigidbatch_prepared(f.in));
          f.prepared->run();
          f.prepared->result(f.out);
          if (!detail::check_or_skip(state, max_relative_difference(f.out, f.want), op.tolerance)) return;
          for (auto _ : state) {
            f.prepared->run();
            benchmark::ClobberMemory();
          }
        } else {
          op.rigidbatch(f.in, f.out);
          if (!detail::check_or_skip(state, max_relative_difference(f.out, f.want), op.tolerance)) return;
          for (auto _ : state) {
            op.rigidbatch(f.in, f.out);
            benchmark::ClobberMemory();
          }
        }
        detail::set_counters(state, n, bytes);
      }));
    }
  }
}

}  // namespace rigidbatch::bench
