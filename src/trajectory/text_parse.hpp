#pragma once
// Parsing lines of TUM, KITTI and EuRoC text into the planes of a trajectory: one range of whole
// lines at a time, so that a block can be split between threads at line boundaries.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rigidbatch/trajectory/io.hpp"

namespace rigidbatch::trajectory::detail {

// What one range of lines gave: its poses in the file's own representation (7 planes for TUM and
// EuRoC, 12 for KITTI), its line count, and the first error, if any (message without the file and
// line, which the caller knows: error_line counts from the range's first line, 1-based).
template <class T>
struct parsed_lines {
  std::vector<double> stamps;
  std::vector<std::int64_t> stamps_ns;
  std::array<std::vector<T>, 12> planes;
  std::size_t lines = 0;
  std::size_t normalised = 0;
  std::size_t first_pose_line = 0;  // 1-based within the range, 0 when there is no pose
  bool failed = false;
  std::size_t error_line = 0;
  std::string error;

  void clear();
};

// The representation a text format is parsed into. CSV rotation vectors and Euler angles are
// parsed into planes 3-5 as they are and turned into quaternions by the reader (with the kernels).
inline rotation native_rotation(format f, csv_rotation c) {
  return f == format::kitti || (f == format::csv && c == csv_rotation::matrix) ? rotation::matrix
                                                                              : rotation::quaternion;
}

// Parses [begin, end), whole lines (the last may lack its newline). Stops at the first error.
template <class T>
void parse_lines(format f, csv_rotation csv, const char* begin, const char* end, double quat_tolerance,
                 bool require_increasing, parsed_lines<T>& out);

// Only the first field of each line, a number of seconds (a KITTI times file).
void parse_stamp_lines(const char* begin, const char* end, bool require_increasing, parsed_lines<double>& out);

// Counts fields of the first data line of [begin, end) split by whitespace (0 if none).
std::size_t count_fields_of_first_line(const char* begin, const char* end);

// One whole field as a finite double (std::from_chars); false with the reason in why (empty,
// not a number, trailing characters, out of range, NaN or Inf).
bool read_finite(std::string_view field, double& v, std::string& why);

// "'text'" quoted for a message, shortened when long.
std::string quote(const char* b, const char* e);

}  // namespace rigidbatch::trajectory::detail
