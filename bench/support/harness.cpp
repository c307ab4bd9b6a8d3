#include "support/harness.hpp"

#include <algorithm>

#include "rigidbatch/dispatch.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {

namespace {
bool wall_clock = false;
int threads = 1;
}  // namespace
bool wall_clock_timing() { return wall_clock; }
void set_wall_clock_timing(bool on) { wall_clock = on; }
int kernel_threads() { return threads; }
void set_kernel_threads(int n) { threads = n; }

fixture_slot& current_fixture() {
  static fixture_slot slot;
  return slot;
}

std::map<std::string, std::function<void()>>& families() {
  static std::map<std::string, std::function<void()>> f;
  return f;
}

bool set_isa_or_skip(benchmark::State& state, const std::string& isa) {
  const auto available = available_isas();
  if (std::find(available.begin(), available.end(), isa) == available.end()) {
    state.SkipWithError(("this CPU does not support " + isa).c_str());
    return false;
  }
  force_isa(isa);
  return true;
}

}  // namespace rigidbatch::bench
