// Chooses the ISA kernels run on: once, race-free, overridable (baseline code).
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <iterator>
#include <string>

#include "dispatch/active_table.hpp"
#include "dispatch/cpu_features.hpp"
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch::detail {
namespace {

#define RB_CALL_FILL(family, isa)                                                                     \
  if (!fill_##family##_##isa(f32, f64, table_signature()))                                           \
    throw rigidbatch::error("rigidbatch: the " #isa " kernels of the " #family                         \
                            " family were compiled from other operation rows than the dispatcher "   \
                            "(an object left stale by an interrupted build?); rebuild the library");
#define RB_ISA_ROW(isa, arch, bytes, flags)                                  \
  void fill_all_##isa(kernel_table<float>& f32, kernel_table<double>& f64) { \
    RB_FAMILIES(RB_CALL_FILL, isa)                                           \
  }
#include "built_isas.def"
#undef RB_ISA_ROW
#undef RB_CALL_FILL

// The rows of isas.def, from the baseline up.
struct isa_row {
  const char* name;
  std::size_t register_bytes;
  bool cpu_features::*supported;
  void (*fill)(kernel_table<float>&, kernel_table<double>&);
};
constexpr isa_row isa_rows[] = {
#define RB_ISA_ROW(isa, arch, bytes, flags) {#isa, bytes, &cpu_features::isa, &fill_all_##isa},
#include "built_isas.def"
#undef RB_ISA_ROW
};
constexpr int isa_count = static_cast<int>(std::size(isa_rows));

bool supported(int i) { return detect_cpu_features().*isa_rows[i].supported; }

const isa_tables* all_tables() {
  static const isa_tables* const tables = [] {
    static isa_tables t[isa_count];
    for (int i = 0; i < isa_count; ++i) {
      t[i].name = isa_rows[i].name;
      // Only the sets this CPU has: a fill function is compiled with its set's flags (its table
      // stores are VEX-encoded in the AVX objects) and faults on a CPU without them (SIGILL on a
      // Nehalem, found by running the suite under qemu-x86_64 -cpu Nehalem). The other tables
      // stay empty; forcing their set is an error (find_isa).
      if (supported(i)) isa_rows[i].fill(t[i].f32, t[i].f64);
    }
    return t;
  }();
  return tables;
}

std::string available_list() {
  std::string s;
  for (int i = 0; i < isa_count; ++i)
    if (supported(i)) s += (s.empty() ? "" : ", ") + std::string(isa_rows[i].name);
  return s;
}

// Index of `name`, or an error naming `who` and what the CPU has.
int find_isa(std::string_view name, const char* who) {
  for (int i = 0; i < isa_count; ++i) {
    if (name != isa_rows[i].name) continue;
    if (!supported(i))
      throw rigidbatch::error(std::string(who) + ": this CPU does not support '" + std::string(name) +
                              "'; it supports: " + available_list());
    return i;
  }
  throw rigidbatch::error(std::string(who) + ": unknown instruction set '" + std::string(name) +
                          "'; this CPU supports: " + available_list());
}

int best_isa() {
  int best = 0;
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
    if (detail::supported(i)) v.emplace_back(detail::isa_rows[i].name);
  return v;
}

std::vector<std::string> compiled_isas() {
  std::vector<std::string> v;
  for (const auto& row : detail::isa_rows) v.emplace_back(row.name);
  return v;
}

std::size_t register_bytes(std::string_view isa) {
  for (const auto& row : detail::isa_rows)
    if (isa == row.name) return row.register_bytes;
  throw error("rigidbatch::register_bytes: unknown instruction set '" + std::string(isa) + "'");
}

void force_isa(std::string_view name) {
  const int i = detail::find_isa(name, "rigidbatch::force_isa");
  detail::active.store(&detail::all_tables()[i], std::memory_order_release);
}

void reset_isa() { detail::active.store(detail::default_tables(), std::memory_order_release); }

}  // namespace rigidbatch
