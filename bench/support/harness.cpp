#include "support/harness.hpp"

#include <algorithm>

#include "rigidbatch/dispatch.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {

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
