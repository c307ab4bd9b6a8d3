#include "support/summary_reporter.hpp"

#include <cstdio>
#include <sstream>

#include "support/harness.hpp"

namespace rigidbatch::bench {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string p;
  while (std::getline(in, p, sep)) parts.push_back(p);
  return parts;
}

}  // namespace

void summary_reporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& r : runs) {
    if (r.error_occurred && r.error_message.find("does not support") == std::string::npos) ++failures_;
    if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
    const auto parts = split(r.benchmark_name(), '/');
    if (parts.size() < 5) continue;
    row x;
    x.op = parts[0], x.impl = parts[1], x.arch = parts[2], x.type = parts[3];
    x.n = std::stoull(parts[4]);
    // The time Google Benchmark's items/s and bytes/s use (support/harness.hpp, timed()).
    const double seconds =
        (wall_clock_timing() ? r.real_accumulated_time : r.cpu_accumulated_time) / static_cast<double>(r.iterations);
    x.ns_per_element = seconds * 1e9 / static_cast<double>(x.n);
    const auto b = r.counters.find("bytes_per_second");
    if (b != r.counters.end()) x.bytes_per_second = b->second.value;
    rows_.push_back(x);
  }
}

void summary_reporter::Finalize() {
  ConsoleReporter::Finalize();
  std::map<std::string, const row*> peers;  // "<op>/<impl>/<type>/<n>" -> row
  std::map<std::size_t, double> triad;      // n -> bytes/s
  for (const row& r : rows_) {
    if (r.impl == "stream") triad[r.n] = r.bytes_per_second;
    else if (r.impl != "rigidbatch") peers[r.op + "/" + r.impl + "/" + r.type + "/" + std::to_string(r.n)] = &r;
  }
  auto ratio = [&](const row& r, const char* impl) {
    const auto p = peers.find(r.op + "/" + impl + "/" + r.type + "/" + std::to_string(r.n));
    return p == peers.end() ? 0.0 : p->second->ns_per_element / r.ns_per_element;
  };
  std::printf("\n%-28s %-7s %-4s %8s %10s %9s %9s %9s %9s\n", "summary: op", "isa", "type", "N",
              "ns/elem", "x ref", "x eigen", "% triad", "% floor");
  for (const row& r : rows_) {
    if (r.impl != "rigidbatch") continue;
    const double vs_ref = ratio(r, "reference"), vs_eigen = ratio(r, "eigen");
    const auto t = triad.find(r.n);
    const double vs_floor = ratio(r, "traffic");
    char ref_s[16] = "-", eigen_s[16] = "-", bw_s[16] = "-", floor_s[16] = "-";
    if (vs_floor > 0) std::snprintf(floor_s, sizeof floor_s, "%.0f%%", 100 * vs_floor);
    if (vs_ref > 0) std::snprintf(ref_s, sizeof ref_s, "%.1f", vs_ref);
    if (vs_eigen > 0) std::snprintf(eigen_s, sizeof eigen_s, "%.1f", vs_eigen);
    if (r.n >= (1u << 22) && t != triad.end() && t->second > 0)
      std::snprintf(bw_s, sizeof bw_s, "%.0f%%", 100 * r.bytes_per_second / t->second);
    std::printf("%-28s %-7s %-4s %8zu %10.3f %9s %9s %9s %9s\n", r.op.c_str(), r.arch.c_str(),
                r.type.c_str(), r.n, r.ns_per_element, ref_s, eigen_s, bw_s, floor_s);
  }
  if (failures_) std::printf("\n%d benchmark rows FAILED their result check\n", failures_);
  std::fflush(stdout);
}

}  // namespace rigidbatch::bench
