#pragma once
// Each bench/<family>_bench.cpp adds its rows with RIGIDBATCH_BENCHMARKS(family) { ... }; main
// registers the families in name order after the STREAM-like row, so runs list rows the same way.
#include <functional>
#include <map>
#include <string>

namespace rigidbatch::bench {

std::map<std::string, std::function<void()>>& families();

struct family_registrar {
  family_registrar(const std::string& name, std::function<void()> fn) { families()[name] = std::move(fn); }
};

}  // namespace rigidbatch::bench

#define RIGIDBATCH_BENCHMARKS(family)                                                         \
  static void register_##family##_benchmarks();                                               \
  static const ::rigidbatch::bench::family_registrar family##_registrar(#family,               \
                                                                       register_##family##_benchmarks); \
  static void register_##family##_benchmarks()
