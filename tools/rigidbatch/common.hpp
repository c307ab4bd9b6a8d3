#pragma once
// What the subcommands share: options every command has, the exit codes, timing, the output of
// statistics, and fixed poses given on the command line.
#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

#include "rigidbatch/trajectory/io.hpp"
#include "rigidbatch/trajectory/metrics.hpp"

namespace rbtool {

namespace tr = rigidbatch::trajectory;

// Exit codes: 0 success, 1 bad data (or a file that cannot be read or written), 2 bad usage.
constexpr int exit_data = 1;
constexpr int exit_usage = 2;

// A usage error found after parsing (e.g. a pose argument with the wrong count of numbers).
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --threads and --arch, applied before any command runs.
struct global_options {
  int threads = 0;
  std::string arch;
};
void apply(const global_options& g);
int threads_option();

// Adds a --NAME-format option (tum, kitti, euroc, npy, auto) to a command.
void add_format_option(CLI::App* cmd, const std::string& name, std::string& value, const std::string& what);

// A pose as 7 numbers "tx ty tz qx qy qz qw" (TUM order) or 12 (KITTI's row-major 3x4): its
// 12 scalars (R row-major, then t). Throws usage_error otherwise.
std::array<double, 12> parse_pose(const std::string& text, const std::string& option);

// Seconds since construction.
class stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// "rigidbatch: 42% of FILE" on stderr, rewritten in place, when stderr is a terminal (long
// conversions); nothing otherwise, so logs and tests see no progress lines.
class progress {
 public:
  explicit progress(std::string path);
  ~progress();
  void update(std::size_t done_bytes, std::size_t total_bytes);

 private:
  std::string path_;
  bool on_;
  int last_ = -1;
};

// The shortest text that reads back as the same double.
std::string shortest(double v);

// Prints statistics as a table, or as one JSON object with the keys pairs, rmse, mean, median,
// std, min, max.
void print_statistics(const std::string& title, const tr::statistics& s, bool json);

// Reads a whole file as double-precision poses (12 planes, or 7 for repr quaternion), printing
// the reader's warning (if any).
tr::pose_stream<double> read_poses(const std::string& path, const std::string& fmt, const std::string& times = "",
                                   tr::rotation repr = tr::rotation::matrix);

using rigidbatch::trajectory::holds_translation_quat;
// The quaternions of a tq result as the 12-plane route writes them (pose_to_translation_quat):
// unit (products keep |q| of their inputs, and the reader leaves q within its tolerance of unit
// as read) and w >= 0.
void canonical_quaternions(tr::pose_stream<double>& s);

// Subcommands: each adds itself to the app and returns what runs it once the command line is
// parsed (and --threads, --arch applied). Option values live in what the runner captures.
struct command {
  CLI::App* app;
  std::function<void()> run;
};
command add_convert(CLI::App& app);
command add_transform(CLI::App& app);
command add_transform_cloud(CLI::App& app);
command add_relative(CLI::App& app);
command add_resample(CLI::App& app);
command add_ape(CLI::App& app);
command add_rpe(CLI::App& app);
command add_velocity(CLI::App& app);
command add_info(CLI::App& app);
command add_demo(CLI::App& app);

}  // namespace rbtool
