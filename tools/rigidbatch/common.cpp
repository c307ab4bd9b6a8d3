#include "common.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/quat.hpp"

namespace rbtool {

namespace {
global_options globals;
}

void apply(const global_options& g) {
  globals = g;
  if (g.threads < 0) throw usage_error("--threads must be 0 (all) or more");
  if (g.threads > 0) rigidbatch::set_num_threads(g.threads);
  if (!g.arch.empty()) {
    try {
      rigidbatch::force_isa(g.arch);
    } catch (const rigidbatch::error& e) {
      throw usage_error(std::string("--arch: ") + e.what());
    }
  }
}

int threads_option() { return globals.threads; }

progress::progress(std::string path) : path_(std::move(path)), on_(::isatty(STDERR_FILENO) == 1) {}

progress::~progress() {
  if (on_ && last_ >= 0) std::fprintf(stderr, "\n");
}

void progress::update(std::size_t done, std::size_t total) {
  if (!on_ || total == 0) return;
  const int percent = static_cast<int>(100.0 * double(done) / double(total));
  if (percent == last_) return;
  last_ = percent;
  std::fprintf(stderr, "\rrigidbatch: %3d%% of %s", percent, path_.c_str());
  std::fflush(stderr);
}

void add_format_option(CLI::App* cmd, const std::string& name, std::string& value, const std::string& what) {
  cmd->add_option("--" + name + "-format", value, "format of " + what + " (default: from the extension and content)")
      ->check(CLI::IsMember({"auto", "tum", "kitti", "euroc", "npy", "csv"}));
}

std::array<double, 12> parse_pose(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    double x = 0;
    auto [p, ec] = std::from_chars(word.data(), word.data() + word.size(), x);
    if (ec != std::errc() || p != word.data() + word.size() || !std::isfinite(x))
      throw usage_error(option + ": '" + word + "' is not a finite number");
    v.push_back(x);
  }
  std::array<double, 12> g{};
  if (v.size() == 7) {
    const double x = v[3], y = v[4], z = v[5], w = v[6];
    const double n2 = x * x + y * y + z * z + w * w;
    if (n2 == 0) throw usage_error(option + ": the quaternion is zero");
    const double s = 2 / n2;
    const double R[9] = {1 - s * (y * y + z * z), s * (x * y - w * z),     s * (x * z + w * y),
                         s * (x * y + w * z),     1 - s * (x * x + z * z), s * (y * z - w * x),
                         s * (x * z - w * y),     s * (y * z + w * x),     1 - s * (x * x + y * y)};
    for (int k = 0; k < 9; ++k) g[k] = R[k];
    for (int k = 0; k < 3; ++k) g[9 + k] = v[k];
    return g;
  }
  if (v.size() == 12) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) g[3 * r + c] = v[4 * r + c];
      g[9 + r] = v[4 * r + 3];
    }
    return g;
  }
  throw usage_error(option + ": expected 7 numbers (tx ty tz qx qy qz qw) or 12 (a row-major 3x4 [R | t]), found " +
                    std::to_string(v.size()));
}

std::string shortest(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void print_statistics(const std::string& title, const tr::statistics& s, bool json) {
  if (json) {
    std::cout << "{\"pairs\": " << s.pairs << ", \"rmse\": " << shortest(s.rmse) << ", \"mean\": " << shortest(s.mean)
              << ", \"median\": " << shortest(s.median) << ", \"std\": " << shortest(s.std)
              << ", \"min\": " << shortest(s.min) << ", \"max\": " << shortest(s.max) << "}\n";
    return;
  }
  std::printf("%s\n", title.c_str());
  std::printf("  pairs   %zu\n", s.pairs);
  const std::pair<const char*, double> rows[] = {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median},
                                                 {"std", s.std},   {"min", s.min},   {"max", s.max}};
  for (auto& [name, value] : rows) std::printf("  %-7s %.9g\n", name, value);
}

tr::pose_stream<double> read_poses(const std::string& path, const std::string& fmt, const std::string& times,
                                   tr::rotation repr) {
  tr::read_options opt;
  opt.fmt = tr::parse_format(fmt.empty() ? "auto" : fmt);
  opt.repr = repr;
  opt.times_path = times;
  opt.threads = threads_option();
  tr::reader<double> r(path, opt);
  tr::pose_stream<double> all, chunk;
  all.repr = repr;
  while (r.next(chunk)) all.append(chunk);
  if (!r.warning().empty()) std::cerr << "rigidbatch: warning: " << r.warning() << "\n";
  return all;
}

void canonical_quaternions(tr::pose_stream<double>& s) {
  auto q = s.quaternion();
  rigidbatch::quat_normalize(q, q);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (q.plane[0][i] < 0)
      for (std::size_t k = 0; k < 4; ++k) q.plane[k][i] = -q.plane[k][i];
}

}  // namespace rbtool
