#pragma once
// Console output plus, at the end, one line per kernel row: ns per element and its ratio to the
// scalar reference and to the Eigen loop of the same op/type/N, and (at 4 Mi) its bytes/s as a
// share of the STREAM-like triad measured in the same run.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace rigidbatch::bench {

class summary_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;
  // Rows whose result check failed (rows skipped because the CPU lacks their ISA do not count).
  int failures() const { return failures_; }

 private:
  struct row {
    std::string op, impl, arch, type;
    std::size_t n = 0;
    double ns_per_element = 0;
    double bytes_per_second = 0;
  };
  std::vector<row> rows_;
  int failures_ = 0;
};

}  // namespace rigidbatch::bench
