// Chooses the ISA kernels run on: once, race-free, overridable (baseline code).
#include <atomic>
#include <cstdlib>
#include <string>

#include "dispatch/active_table.hpp"
#include "dispatch/cpu_features.hpp"
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch::detail {
namespace {

#define RB_CALL_FILL(family, isa) fill_##family##_##isa(f32, f64);
#define RB_DEFINE_FILL_ALL(isa)                                              \
  void fill_all_##isa(kernel_table<float>& f32, kernel_table<double>& f64) { \
    RB_FAMILIES(RB_CALL_FILL, isa)                                           \
  }
RB_DEFINE_FILL_ALL(sse2)
RB_DEFINE_FILL_ALL(sse4_2)
RB_DEFINE_FILL_ALL(avx2)
RB_DEFINE_FILL_ALL(avx512)
#undef RB_DEFINE_FILL_ALL
#undef RB_CALL_FILL

enum isa_index { isa_sse2, isa_sse4_2, isa_avx2, isa_avx512, isa_count };
constexpr const char* isa_names[isa_count] = {"sse2", "sse4_2", "avx2", "avx512"};

bool supported(int i) {
  const cpu_features& f = detect_cpu_features();
  switch (i) {
    case isa_sse2: return true;
    case isa_sse4_2: return f.sse4_2;
    case isa_avx2: return f.avx2_fma;
    case isa_avx512: return f.avx512;
    default: return false;
  }
}

const isa_tables* all_tables() {
  static const isa_tables* const tables = [] {
    static isa_tables t[isa_count];
    void (*fill[isa_count])(kernel_table<float>&, kernel_table<double>&) = {
        fill_all_sse2, fill_all_sse4_2, fill_all_avx2, fill_all_avx512};
    for (int i = 0; i < isa_count; ++i) {
      t[i].name = isa_names[i];
      fill[i](t[i].f32, t[i].f64);
    }
    return t;
  }();
  return tables;
}

std::string available_list() {
  std::string s;
  for (int i = 0; i < isa_count; ++i)
    if (supported(i)) s += (s.empty() ? "" : ", ") + std::string(isa_names[i]);
  return s;
}

// Index of `name`, or an error naming `who` and what the CPU has.
int find_isa(std::string_view name, const char* who) {
  for (int i = 0; i < isa_count; ++i) {
    if (name != isa_names[i]) continue;
    if (!supported(i))
      throw rigidbatch::error(std::string(who) + ": this CPU does not support '" + std::string(name) +
                              "'; it supports: " + available_list());
    return i;
  }
  throw rigidbatch::error(std::string(who) + ": unknown instruction set '" + std::string(name) +
                          "'; this CPU supports: " + available_list());
}

int best_isa() {
  int best = isa_sse2;
  for (int i = 0; i < isa_count; ++i)
    if (supported(i)) best = i;
  return best;
}

std::atomic<const isa_tables*> active{nullptr};

const isa_tables* default_tables() {
  const char* env = std::getenv("RIGIDBATCH_ARCH");
  const int i = (env && *env) ? find_isa(env, "RIGIDBATCH_ARCH") : best_isa();
  return &all_tables()[i];
}

}  // namespace

const isa_tables& active_tables() {
  const isa_tables* t = active.load(std::memory_order_acquire);
  if (t) return *t;
  const isa_tables* chosen = default_tables();
  // Another thread may have chosen first (or forced a set): keep whichever landed.
  if (active.compare_exchange_strong(t, chosen, std::memory_order_acq_rel)) return *chosen;
  return *t;
}

}  // namespace rigidbatch::detail

namespace rigidbatch {

std::string active_isa() { return detail::active_tables().name; }

std::vector<std::string> available_isas() {
  std::vector<std::string> v;
  for (int i = 0; i < detail::isa_count; ++i)
    if (detail::supported(i)) v.emplace_back(detail::isa_names[i]);
  return v;
}

std::vector<std::string> compiled_isas() {
  return {std::begin(detail::isa_names), std::end(detail::isa_names)};
}

void force_isa(std::string_view name) {
  const int i = detail::find_isa(name, "rigidbatch::force_isa");
  detail::active.store(&detail::all_tables()[i], std::memory_order_release);
}

void reset_isa() { detail::active.store(detail::default_tables(), std::memory_order_release); }

}  // namespace rigidbatch
