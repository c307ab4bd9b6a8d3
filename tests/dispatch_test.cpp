// Runtime dispatch: what is available, forcing a set (API and RIGIDBATCH_ARCH), and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/so3.hpp"
#include "support/so3_inputs.hpp"

namespace rigidbatch::test {
namespace {

// The CPU's flags as the kernel reports them (it hides AVX/AVX-512 when the OS does not enable
// their register state), an independent source to check detection against.
std::set<std::string> proc_cpuinfo_flags() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::set<std::string> flags;
    for (std::string w; words >> w;) flags.insert(w);
    return flags;
  }
  return {};
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(Dispatch, DetectionAgreesWithTheOperatingSystem) {
  const auto flags = proc_cpuinfo_flags();
  if (flags.empty()) GTEST_SKIP() << "no /proc/cpuinfo";
  // Under user-mode emulation (qemu-x86_64 -cpu Nehalem) CPUID is the emulated model's but
  // /proc/cpuinfo is the host's: CI then states the model's sets instead (next test).
  if (std::getenv("RIGIDBATCH_EXPECT_ISAS"))
    GTEST_SKIP() << "RIGIDBATCH_EXPECT_ISAS is set: an emulated CPU, which /proc/cpuinfo does not describe";
  auto all = [&](std::initializer_list<const char*> names) {
    return std::all_of(names.begin(), names.end(), [&](const char* f) { return flags.count(f) > 0; });
  };
  const auto isas = available_isas();
  // A build may compile some sets only (RIGIDBATCH_ISA_SUBSET): those the CPU has are available.
  const auto compiled = compiled_isas();
  auto expected = [&](const char* isa, std::initializer_list<const char*> names) { return has(compiled, isa) && all(names); };
  EXPECT_EQ(isas.front(), "sse2");
  EXPECT_EQ(has(isas, "sse4_2"), expected("sse4_2", {"sse4_1", "sse4_2", "ssse3", "popcnt"}));
  EXPECT_EQ(has(isas, "avx2"), expected("avx2", {"avx", "avx2", "fma"}));
  EXPECT_EQ(has(isas, "avx512"), expected("avx512", {"avx2", "fma", "avx512f", "avx512cd", "avx512dq", "avx512bw", "avx512vl"}));
}

// Under an emulated CPU model CI says which sets it has (RIGIDBATCH_EXPECT_ISAS=sse2,sse4_2 for
// qemu -cpu Nehalem): detection must find exactly those, and pick the last.
TEST(Dispatch, DetectionFindsTheSetsTheEnvironmentExpects) {
  const char* expected = std::getenv("RIGIDBATCH_EXPECT_ISAS");
  if (!expected) GTEST_SKIP() << "RIGIDBATCH_EXPECT_ISAS is not set";
  std::string joined;
  for (const std::string& isa : available_isas()) joined += (joined.empty() ? "" : ",") + isa;
  EXPECT_EQ(joined, expected);
  if (!std::getenv("RIGIDBATCH_ARCH")) {
    reset_isa();
    EXPECT_EQ(active_isa(), available_isas().back());
  }
}

TEST(Dispatch, DefaultIsTheBestAvailable) {
  if (std::getenv("RIGIDBATCH_ARCH")) GTEST_SKIP() << "RIGIDBATCH_ARCH is set";
  reset_isa();
  EXPECT_EQ(active_isa(), available_isas().back());
}

TEST(Dispatch, ForcingEverySetTakesEffect) {
  for (const std::string& isa : available_isas()) {
    force_isa(isa);
    EXPECT_EQ(active_isa(), isa);
  }
  reset_isa();
}

// Forcing must change the code that runs, not only the name: the FMA-based sets round
// differently from SSE2 on some inputs.
TEST(Dispatch, ForcingChangesTheKernelThatRuns) {
  const auto isas = available_isas();
  if (!has(isas, "avx2")) GTEST_SKIP() << "needs avx2 beside sse2";
  const auto phi = random_rotation_vectors<double>(20000, 3, 77);
  rot3_batch<double> a(phi.size()), b(phi.size());
  force_isa("sse2");
  so3_exp(phi, a);
  force_isa("avx2");
  so3_exp(phi, b);
  reset_isa();
  bool differs = false;
  for (std::size_t k = 0; k < 9 && !differs; ++k)
    differs = std::memcmp(a.plane(k), b.plane(k), phi.size() * sizeof(double)) != 0;
  EXPECT_TRUE(differs) << "sse2 and avx2 gave bit-identical results on 20000 inputs";
}

TEST(Dispatch, UnknownNameIsAnErrorListingWhatTheCpuHas) {
  try {
    force_isa("avx1024");
    FAIL() << "no exception";
  } catch (const rigidbatch::error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("force_isa"), std::string::npos) << m;
    EXPECT_NE(m.find("'avx1024'"), std::string::npos) << m;
    EXPECT_NE(m.find("sse2"), std::string::npos) << m;
  }
  EXPECT_EQ(active_isa(), available_isas().back()) << "a failed force must change nothing";
}

TEST(Dispatch, UnsupportedSetIsAnError) {
  for (const std::string& isa : compiled_isas()) {
    if (has(available_isas(), isa)) continue;
    EXPECT_THROW(force_isa(isa), rigidbatch::error) << isa;
    return;
  }
  GTEST_SKIP() << "this CPU supports every compiled set";
}

TEST(Dispatch, EnvironmentVariableForcesASet) {
  for (const std::string& isa : available_isas()) {
    ::setenv("RIGIDBATCH_ARCH", isa.c_str(), 1);
    reset_isa();
    EXPECT_EQ(active_isa(), isa);
  }
  ::setenv("RIGIDBATCH_ARCH", "neon", 1);
  try {
    reset_isa();
    FAIL() << "no exception";
  } catch (const rigidbatch::error& e) {
    EXPECT_NE(std::string(e.what()).find("RIGIDBATCH_ARCH"), std::string::npos) << e.what();
  }
  ::unsetenv("RIGIDBATCH_ARCH");
  reset_isa();
  EXPECT_EQ(active_isa(), available_isas().back());
}

}  // namespace
}  // namespace rigidbatch::test
