#pragma once
// Reading and writing pose streams: TUM, KITTI odometry, EuRoC CSV and NumPy .npy.
//
//   tum    one pose a line: "t tx ty tz qx qy qz qw" (seconds; scalar-last quaternion)
//   kitti  one pose a line: the 12 numbers of the row-major 3x4 [R | p]; times in an optional
//          separate file of one number a line (read_options::times_path), else the frame index
//   euroc  CSV: "stamp_ns, px, py, pz, qw, qx, qy, qz[, any further columns]", '#' header line
//   csv    "t, tx, ty, tz, <rotation>" with the rotation in any representation (csv_rotation):
//          quaternion w x y z or x y z w, rotation vector, row-major matrix, Euler xyz or zyx
//          angles (radians, in the order of the product: R = Rx Ry Rz resp. Rz Ry Rx); '#' header
//   npy    a 2-D little-endian float64 or float32 array, C order: (N, 8) columns as TUM, or (N, 12)
//          as KITTI (stamps then the index). Written as (N, 8) float64 from the quaternion form,
//          (N, 12) from the matrix form.
//
// Text is read in blocks of read_options::block_bytes, each split between the threads at line
// boundaries and parsed with std::from_chars; a reader holds one block and its poses at a time, so
// a file of any size streams through bounded memory. Whitespace is lenient (spaces and tabs in any
// number, CR before LF, blank lines, '#' to the end of a line is a comment); values are strict:
// each field must be one whole finite number (no "nan", "inf", "1.5x", "0x10"), EuRoC stamps an
// integer. A quaternion whose squared norm is off 1 by more than quat_tolerance is normalised and
// counted (read_stats::normalised, and reader::warning()); a zero quaternion is an error.
// Errors are io_error, naming the file, the line, the field and what was expected:
//   "traj.txt:17: field 4 (tz): expected a finite number, found 'nan'"
// Numbers are written in the shortest form that reads back to the same value (std::to_chars), so
// reading what was written gives the same bits. Writers write to a temporary file beside the
// target and rename it over the target only when everything was written: a failed write leaves
// the old file (or none) and no partial file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigidbatch/trajectory/trajectory.hpp"

#pragma GCC visibility push(default)
namespace rigidbatch::trajectory {

enum class format { automatic, tum, kitti, euroc, npy, csv };

// The rotation columns of format::csv.
enum class csv_rotation { quat_wxyz, quat_xyzw, rotvec, matrix, euler_xyz, euler_zyx };
// "quat_wxyz", "quat_xyzw", "rotvec", "matrix", "euler_xyz", "euler_zyx"; rigidbatch::error otherwise.
csv_rotation parse_csv_rotation(const std::string& name);
const char* csv_rotation_name(csv_rotation r);

// Bad data in a file (or a file that cannot be opened or written).
class io_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "tum", "kitti", "euroc", "npy", "csv" (and "auto"); throws rigidbatch::error for another name.
format parse_format(const std::string& name);
const char* format_name(format f);
// From the extension (.npy; .csv is EuRoC) and, for text, the field count of the first line that
// is not blank or a comment (8 TUM, 12 KITTI). Throws io_error when neither tells.
format detect_format(const std::string& path);
// Whether a file holds translation + quaternion poses (TUM, EuRoC), which can then stay 7 planes
// (the tq kernels); fmt: a format name, or "auto" (or empty) to detect it from the file.
bool holds_translation_quat(const std::string& path, const std::string& fmt);

struct read_options {
  format fmt = format::automatic;
  rotation repr = rotation::quaternion;
  std::string times_path;              // KITTI only: one timestamp a line, as many as poses
  csv_rotation csv = csv_rotation::quat_wxyz;  // format::csv only: its rotation columns
  std::size_t block_bytes = 8u << 20;  // text read per block (a line may not be longer)
  double quat_tolerance = 1e-6;        // |q|^2 - 1 beyond this is normalised (and counted)
  bool require_increasing = false;     // stamps must strictly increase (associations need it)
  int threads = 0;                     // 0: rigidbatch::num_threads() (OpenMP's default)
};

struct read_stats {
  std::size_t lines = 0;       // lines read (comments and blank ones included)
  std::size_t poses = 0;       // poses delivered
  std::size_t normalised = 0;  // quaternions that were off unit and were normalised
};

// Streams a file chunk by chunk. next() replaces the chunk's content with the poses of the next
// block (at most max_chunk_poses()) and returns how many; 0 at the end.
template <class T>
class reader {
 public:
  explicit reader(const std::string& path, const read_options& opt = {});
  ~reader();
  reader(const reader&) = delete;
  reader& operator=(const reader&) = delete;

  std::size_t next(pose_stream<T>& chunk);
  format fmt() const;
  const read_stats& stats() const;
  std::size_t max_chunk_poses() const;
  // Bytes of the file consumed so far, and the file's size (0 when it is not a regular file).
  std::size_t bytes_read() const;
  std::size_t file_bytes() const;
  // "file: N quaternions were not unit and were normalised", or "" when none were.
  std::string warning() const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

// The whole file (a loop over reader::next). stats, when given, receives the reader's counts.
template <class T>
pose_stream<T> read_trajectory(const std::string& path, const read_options& opt = {}, read_stats* stats = nullptr);

struct write_options {
  format fmt = format::automatic;  // automatic: from the extension (.npy, .csv, .kitti), else TUM
  std::string times_path;          // KITTI only: also write the stamps there (same all-or-nothing)
  csv_rotation csv = csv_rotation::quat_wxyz;  // format::csv only: its rotation columns
};

// Writes chunk after chunk into a temporary file; commit() renames it onto the target. Destroyed
// without commit() (an exception on the way), it removes the temporary file.
template <class T>
class writer {
 public:
  explicit writer(const std::string& path, const write_options& opt = {});
  ~writer();
  writer(const writer&) = delete;
  writer& operator=(const writer&) = delete;

  void write(const pose_stream<T>& chunk);
  void commit();
  format fmt() const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

template <class T>
void write_trajectory(const std::string& path, const pose_stream<T>& tr, const write_options& opt = {});

extern template class reader<float>;
extern template class reader<double>;
extern template class writer<float>;
extern template class writer<double>;

}  // namespace rigidbatch::trajectory
#pragma GCC visibility pop
